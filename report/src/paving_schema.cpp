// The strict schema of a paving (docs/paving.md). check_paving_schema runs on the JSON document
// before it is read: every field known and present, every array of its exact length, every
// number finite and within bounds, each certificate of the shape its robot needs.
// check_paving_claims runs on the paving read: its cells tile the window and its areas are their
// sums. A paving that fails is refused with one line naming the field, e.g.
// "field 'cells[12].inside.radius': 17 numbers, expected 18". Whether each certificate proves its
// cell is verify's to check.
#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <optional>
#include <queue>
#include <string>
#include <vector>

#include "paving_schema.hpp"
#include "schema.hpp"

namespace catena::workspace {

using nlohmann::json;

namespace {

constexpr double kMaxArea = 4.0 * kMaxCoordinate * kMaxCoordinate;  // [m^2], a window within the bounds
constexpr double kRelativeArea = 1e-9;  // sums of 10^5 areas in double are good to ~1e-11

std::string box_text(double x0, double x1, double y0, double y1) {
  std::string out = "[";  // appended, not "[" + ...: GCC 12 warns falsely (-Wrestrict) on that
  out += number_text(x0) + ", " + number_text(x1) + ", " + number_text(y0) + ", " + number_text(y1) + "]";
  return out;
}

// The window [x0, x1, y0, y1], non-degenerate (a cell's box: check_paving_claims).
void window(const Schema& s, const json& v, const std::string& field) {
  s.numbers(v, field, 4, -kMaxCoordinate, kMaxCoordinate);
  const double x0 = v[0].get<double>(), x1 = v[1].get<double>(), y0 = v[2].get<double>(), y1 = v[3].get<double>();
  if (!(x0 < x1 && y0 < y1)) s.fail(field, "degenerate box " + box_text(x0, x1, y0, y1) + ": x0 < x1 and y0 < y1 expected");
}

// An object whose fields depend on the word at `tag`: that word, read before its fields.
template <class E>
E tagged(const Schema& s, const json& obj, const std::string& field, const char* tag) {
  if (!obj.is_object()) s.fail(field, "must be an object");
  if (!obj.contains(tag)) s.fail(Schema::join(field, tag), "missing");
  return s.name<E>(obj[tag], Schema::join(field, tag));
}

void inside(const Schema& s, const json& c, const std::string& f, int n) {
  s.fields(c, f, {"fixed", "L0", "u", "du_dx", "du_dy", "du_dxx", "du_dxy", "du_dyy", "radius", "sheet"});
  // n - 6 lengths fixed make the IK square (2n + 6 equations in 3n unknowns): paving.hpp.
  const json& fixed = s.array(c["fixed"], f + ".fixed");
  const std::size_t m = std::size_t(n - 6);
  if (fixed.size() != m) s.fail(f + ".fixed", std::to_string(fixed.size()) + " cables, expected " + std::to_string(m) + " (n - 6)");
  long last = 0;
  for (std::size_t k = 0; k < m; ++k) {
    const long cable = s.integer(fixed[k], Schema::item(f + ".fixed", k), 1, n);
    if (cable <= last) s.fail(Schema::item(f + ".fixed", k), "cables must be distinct and increasing");
    last = cable;
  }
  const json& L0 = c["L0"];
  s.numbers(L0, f + ".L0", m, 0.0, kMaxCoordinate);
  for (std::size_t k = 0; k < m; ++k) s.positive(L0[k], Schema::item(f + ".L0", k), kMaxCoordinate);
  const std::size_t unknowns = std::size_t(3 * n) - m;
  for (const char* key : {"u", "du_dx", "du_dy", "du_dxx", "du_dxy", "du_dyy"}) s.numbers(c[key], f + "." + key, unknowns, -kMaxUnknown, kMaxUnknown);
  const json& radius = c["radius"];
  s.numbers(radius, f + ".radius", unknowns, 0.0, kMaxUnknown);
  for (std::size_t k = 0; k < unknowns; ++k)
    if (!(radius[k].get<double>() > 0.0)) s.fail(Schema::item(f + ".radius", k), "must be positive");
  // The sign of det J_q is constant over the cell of 6 cables; with more the Jacobian is not square.
  const long sheet = s.integer(c["sheet"], f + ".sheet", -1, 1);
  if (n == 6 && sheet == 0) s.fail(f + ".sheet", "must be -1 or 1 for 6 cables");
  if (n > 6 && sheet != 0) s.fail(f + ".sheet", "must be 0 for more than 6 cables");
}

void outside(const Schema& s, const json& c, const std::string& f, int n) {
  switch (tagged<OutsideReason>(s, c, f, "reason")) {
    case OutsideReason::equilibrium: {
      s.fields(c, f, {"reason", "y"});
      s.numbers(c["y"], f + ".y", 6, -1e300, 1e300);
      if (std::all_of(c["y"].begin(), c["y"].end(), [](const json& y) { return y.get<double>() == 0.0; }))
        s.fail(f + ".y", "is zero: a wrench direction is not");
      break;
    }
    case OutsideReason::length:
      s.fields(c, f, {"reason", "cable"});
      s.integer(c["cable"], f + ".cable", 1, n);
      break;
  }
}

}  // namespace

void check_paving_schema(const json& j) {
  const Schema s("paving");
  if (!j.is_object() || !j.contains("schema") || j["schema"] != kPavingSchema)
    throw std::runtime_error(std::string("not a catena paving (schema is not ") + kPavingSchema + ")");
  s.fields(j, "", {"schema", "robot", "cables", "slice", "anchors", "window", "window_source", "min_cell", "areas", "cells", "timings",
                   "counts", "notes"});
  s.text(j["robot"], "robot");
  const int n = int(s.integer(j["cables"], "cables", 6, 64));
  check_slice(s, j["slice"], "slice");
  check_anchors(s, j["anchors"], n);
  window(s, j["window"], "window");
  s.name<WindowSource>(j["window_source"], "window_source");
  s.positive(j["min_cell"], "min_cell", kMaxCoordinate);
  s.fields(j["areas"], "areas", {"inside", "outside", "undecided"});
  for (const char* key : {"inside", "outside", "undecided"})
    s.number(j["areas"][key], std::string("areas.") + key, 0.0, kMaxArea);

  const json& cells = s.array(j["cells"], "cells");
  for (std::size_t k = 0; k < cells.size(); ++k) {
    const std::string f = Schema::item("cells", k);
    const json& c = cells[k];
    switch (tagged<CellKind>(s, c, f, "kind")) {
      case CellKind::inside:
        s.fields(c, f, {"box", "kind", "inside"});
        inside(s, c["inside"], f + ".inside", n);
        break;
      case CellKind::outside:
        s.fields(c, f, {"box", "kind", "outside"});
        outside(s, c["outside"], f + ".outside", n);
        break;
      case CellKind::undecided:
        s.fields(c, f, {"box", "kind", "reason"});
        s.name<UndecidedReason>(c["reason"], f + ".reason");
        break;
    }
    s.numbers(c["box"], f + ".box", 4, -kMaxCoordinate, kMaxCoordinate);
  }
  check_timings_counts_notes(s, j);
}

void check_paving_claims(const Paving& p) {
  const Schema s("paving");
  const auto [wx0, wx1, wy0, wy1] = p.window;
  const auto field = [](std::size_t k) { return Schema::item("cells", k) + ".box"; };
  std::map<CellKind, double> sum{{CellKind::inside, 0.0}, {CellKind::outside, 0.0}, {CellKind::undecided, 0.0}};
  for (std::size_t k = 0; k < p.cells.size(); ++k) {
    const Cell& c = p.cells[k];
    if (!(c.x0 < c.x1 && c.y0 < c.y1)) s.fail(field(k), "degenerate box " + box_text(c.x0, c.x1, c.y0, c.y1));
    if (!(c.x0 >= wx0 && c.x1 <= wx1 && c.y0 >= wy0 && c.y1 <= wy1))
      s.fail(field(k), "box " + box_text(c.x0, c.x1, c.y0, c.y1) + " leaves the window " + box_text(wx0, wx1, wy0, wy1));
    sum[c.kind] += c.area();
  }

  // Interiors pairwise disjoint, in O(n log n): sweep x over the cells sorted by x0. The active
  // cells are those whose x-interval's interior meets the current one's (x1 > x0 of the current
  // cell); their y-intervals are pairwise disjoint (each was checked when it came in), so the
  // current cell meets one of them only if it meets its neighbour above or below in y.
  std::vector<std::size_t> order(p.cells.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p.cells[a].x0 < p.cells[b].x0; });
  std::map<double, std::size_t> active;  // y0 -> cell: y0 are distinct among disjoint y-intervals
  using Leaving = std::pair<double, std::size_t>;  // x1, cell
  std::priority_queue<Leaving, std::vector<Leaving>, std::greater<>> leaving;
  for (const std::size_t k : order) {
    const Cell& c = p.cells[k];
    while (!leaving.empty() && leaving.top().first <= c.x0) {
      active.erase(p.cells[leaving.top().second].y0);
      leaving.pop();
    }
    const auto above = active.lower_bound(c.y0);  // the first with y0 >= c.y0
    std::optional<std::size_t> met;
    if (above != active.end() && above->first < c.y1) met = above->second;
    else if (above != active.begin() && p.cells[std::prev(above)->second].y1 > c.y0) met = std::prev(above)->second;
    if (met) s.fail(field(std::max(k, *met)), "overlaps " + Schema::item("cells", std::min(k, *met)));
    active.emplace(c.y0, k);
    leaving.emplace(c.x1, k);
  }

  // Disjoint cells within the window whose areas sum to the window's cover it, but for a set of
  // relative measure kRelativeArea.
  const double window = (wx1 - wx0) * (wy1 - wy0);
  const double total = sum[CellKind::inside] + sum[CellKind::outside] + sum[CellKind::undecided];
  if (std::abs(total - window) > kRelativeArea * window)
    s.fail("cells", "the cells' areas sum to " + number_text(total) + " m^2, the window's is " + number_text(window) +
                        " m^2: they do not tile it");
  const std::pair<CellKind, double> stated[] = {
      {CellKind::inside, p.inside_area}, {CellKind::outside, p.outside_area}, {CellKind::undecided, p.undecided_area}};
  for (const auto& [kind, area] : stated)
    if (std::abs(area - sum[kind]) > kRelativeArea * std::max(area, sum[kind]))
      s.fail("areas." + to_string(kind), "states " + number_text(area) + " m^2, its cells sum to " +
                                             number_text(sum[kind]) + " m^2");
}

}  // namespace catena::workspace
