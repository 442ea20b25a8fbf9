// The paving's JSON (report/paving.hpp, docs/paving.md): a synthetic paving (a quadtree split of a
// window, every kind and reason, random doubles over their whole mantissa) reads back bit for
// bit; every departure from the schema, and cells that do not tile the window, are refused with
// one line naming the field; 10^5 cells are written and read.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "catena/report/names.hpp"
#include "catena/report/paving.hpp"

namespace {

using namespace catena::workspace;
using nlohmann::json;

class Synthetic {
 public:
  explicit Synthetic(int cables, unsigned seed = 7) : rng_(seed) {
    p_.robot = "synthetic";
    p_.cables = cables;
    for (int i = 0; i < cables; ++i) p_.anchors.push_back({double(i), -0.5 * i, 5.0 + 0.25 * i});
    p_.slice.z = 2.5;
    p_.slice.T = 505.25;
    p_.slice.L_max = cables > 6 ? 12.75 : 0.0;
    p_.slice.has_h = cables > 6;
    p_.slice.h = cables > 6 ? 0.3 : 0.0;  // no h: none written, 0 read
    p_.slice.model = cables > 6 ? CableModel::ideal : CableModel::sagging;
    p_.slice.tension = TensionForm::A;
    p_.window = {-1.3, 2.7, 0.1, 3.4};  // not dyadic: the split points carry rounding
    p_.window_source = WindowSource::given;
    p_.min_cell = 0.01;
    p_.timings = {{"split", 0.125}, {"total", 3.0 / 7.0}};
    p_.counts = {{"krawczyk", 1234}};
    p_.notes = {"a synthetic paving"};
  }

  // A quadtree: the first two levels always split, the next three with probability 2/3 (about
  // 360 leaves).
  Paving quadtree() {
    split(p_.window[0], p_.window[1], p_.window[2], p_.window[3], 0);
    return finish();
  }
  // An nx x ny grid of the window.
  Paving grid(int nx, int ny) {
    const auto [x0, x1, y0, y1] = p_.window;
    const auto at = [](double a, double b, int i, int n) { return i == n ? b : a + (b - a) * i / n; };
    for (int i = 0; i < nx; ++i)
      for (int k = 0; k < ny; ++k) leaf(at(x0, x1, i, nx), at(x0, x1, i + 1, nx), at(y0, y1, k, ny), at(y0, y1, k + 1, ny));
    return finish();
  }

 private:
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  std::vector<double> numbers(std::size_t n, double lo, double hi) {
    std::vector<double> v(n);
    for (double& x : v) x = uniform(lo, hi);
    return v;
  }

  void split(double x0, double x1, double y0, double y1, int depth) {
    if (depth < 2 || (depth < 5 && rng_() % 3 != 0)) {
      const double xm = 0.5 * (x0 + x1), ym = 0.5 * (y0 + y1);
      split(x0, xm, y0, ym, depth + 1);
      split(xm, x1, y0, ym, depth + 1);
      split(x0, xm, ym, y1, depth + 1);
      split(xm, x1, ym, y1, depth + 1);
    } else {
      leaf(x0, x1, y0, y1);
    }
  }

  void leaf(double x0, double x1, double y0, double y1) {
    Cell c;
    c.x0 = x0, c.x1 = x1, c.y0 = y0, c.y1 = y1;
    const int n = p_.cables;
    switch (rng_() % 3) {
      case 0: {
        c.kind = CellKind::inside;
        InsideCertificate& in = c.inside;
        for (int k = 0; k < n - 6; ++k) in.fixed.push_back(2 + 2 * k);  // 8 cables: 2, 4
        in.L0 = numbers(in.fixed.size(), 0.5, 20.0);
        const std::size_t m = std::size_t(3 * n) - in.fixed.size();
        in.u = numbers(m, -500.0, 500.0);
        in.du_dx = numbers(m, -1e4, 1e4);
        in.du_dy = numbers(m, -1e4, 1e4);
        in.du_dxx = numbers(m, -1e5, 1e5);
        in.du_dxy = numbers(m, -1e5, 1e5);
        in.du_dyy = numbers(m, -1e5, 1e5);
        in.radius = numbers(m, 1e-12, 1e-3);
        in.sheet = n > 6 ? 0 : (rng_() % 2 ? 1 : -1);
        if (p_.cells.size() % 5 == 0) {  // the doubles whose text is least obvious
          in.u[0] = -0.0;
          in.du_dx[0] = 5e-324;
          in.du_dy[0] = 0.1 + 0.2;
          in.radius[0] = 2.2250738585072014e-308;
        }
        break;
      }
      case 1:
        c.kind = CellKind::outside;
        if (rng_() % 2) {
          c.outside.reason = OutsideReason::equilibrium;
          for (double& y : c.outside.y) y = uniform(-1.0, 1.0);
        } else {
          c.outside.reason = OutsideReason::length;
          c.outside.cable = 1 + int(rng_() % unsigned(n));
        }
        break;
      default:
        c.kind = CellKind::undecided;
        c.undecided = Names<UndecidedReason>::words[rng_() % 4].first;
    }
    p_.cells.push_back(c);
  }

  Paving finish() {
    for (const Cell& c : p_.cells)
      (c.kind == CellKind::inside ? p_.inside_area : c.kind == CellKind::outside ? p_.outside_area : p_.undecided_area) +=
          c.area();
    p_.counts["cells"] = long(p_.cells.size());
    return p_;
  }

  std::mt19937_64 rng_;
  Paving p_;
};

bool same(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }
template <class V>
bool same(const V& a, const V& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (!same(double(a[k]), double(b[k]))) return false;
  return true;
}

void expect_same(const Paving& a, const Paving& b) {
  EXPECT_EQ(a.robot, b.robot);
  EXPECT_EQ(a.cables, b.cables);
  EXPECT_TRUE(same(a.slice.z, b.slice.z) && same(a.slice.orientation, b.slice.orientation) && same(a.slice.T, b.slice.T) &&
              same(a.slice.L_max, b.slice.L_max) && same(a.slice.h, b.slice.h) && a.slice.has_h == b.slice.has_h &&
              a.slice.model == b.slice.model && a.slice.tension == b.slice.tension);
  ASSERT_EQ(a.anchors.size(), b.anchors.size());
  for (std::size_t i = 0; i < a.anchors.size(); ++i) EXPECT_TRUE(same(a.anchors[i], b.anchors[i]));
  EXPECT_TRUE(same(a.window, b.window));
  EXPECT_EQ(a.window_source, b.window_source);
  EXPECT_TRUE(same(a.min_cell, b.min_cell));
  EXPECT_TRUE(same(a.inside_area, b.inside_area) && same(a.outside_area, b.outside_area) &&
              same(a.undecided_area, b.undecided_area));
  EXPECT_EQ(a.timings, b.timings);
  EXPECT_EQ(a.counts, b.counts);
  EXPECT_EQ(a.notes, b.notes);
  ASSERT_EQ(a.cells.size(), b.cells.size());
  for (std::size_t k = 0; k < a.cells.size(); ++k) {
    const Cell &x = a.cells[k], &y = b.cells[k];
    SCOPED_TRACE("cell " + std::to_string(k));
    EXPECT_TRUE(same(x.x0, y.x0) && same(x.x1, y.x1) && same(x.y0, y.y0) && same(x.y1, y.y1));
    EXPECT_EQ(x.kind, y.kind);
    EXPECT_EQ(x.inside.fixed, y.inside.fixed);
    EXPECT_TRUE(same(x.inside.L0, y.inside.L0) && same(x.inside.u, y.inside.u) && same(x.inside.du_dx, y.inside.du_dx) &&
                same(x.inside.du_dy, y.inside.du_dy) && same(x.inside.du_dxx, y.inside.du_dxx) &&
                same(x.inside.du_dxy, y.inside.du_dxy) && same(x.inside.du_dyy, y.inside.du_dyy) &&
                same(x.inside.radius, y.inside.radius));
    EXPECT_EQ(x.inside.sheet, y.inside.sheet);
    EXPECT_EQ(x.outside.reason, y.outside.reason);
    EXPECT_TRUE(same(x.outside.y, y.outside.y));
    EXPECT_EQ(x.outside.cable, y.outside.cable);
    EXPECT_EQ(x.undecided, y.undecided);
  }
}

// The JSON of a paving, for the refusals to edit.
json document(const Paving& p) { return json::parse(to_json_text(p)); }

// `j` is refused with one line naming `field` (and saying `what`, when given).
void expect_refused(const json& j, const std::string& field, const std::string& what = "") {
  try {
    paving_from_json_text(j.dump());
    ADD_FAILURE() << "accepted; expected a refusal naming '" << field << "'";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("field '" + field + "'"), std::string::npos) << m;
    EXPECT_NE(m.find(what), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
}

std::size_t first(const Paving& p, CellKind kind, int reason = -1) {
  for (std::size_t k = 0; k < p.cells.size(); ++k) {
    const Cell& c = p.cells[k];
    if (c.kind != kind) continue;
    if (reason < 0 || (kind == CellKind::outside && int(c.outside.reason) == reason) ||
        (kind == CellKind::undecided && int(c.undecided) == reason))
      return k;
  }
  ADD_FAILURE() << "no cell of kind " << to_string(kind);
  return 0;
}
std::string cell(std::size_t k) { return "cells[" + std::to_string(k) + "]"; }

TEST(PavingNames, EveryWordReadsBack) {
  const auto check = [](auto words, std::size_t size) {
    EXPECT_EQ(words.size(), size);
    for (const auto& [e, w] : words) {
      EXPECT_EQ(to_string(e), w);
      EXPECT_EQ(parse_name<std::remove_cvref_t<decltype(e)>>(w), e);
    }
  };
  check(Names<CellKind>::words, 3);
  check(Names<OutsideReason>::words, 2);
  check(Names<UndecidedReason>::words, 4);
  check(Names<WindowSource>::words, 2);
  EXPECT_EQ(word_list<UndecidedReason>(), "min-cell, no-solution, max-cells, cancelled");
  EXPECT_FALSE(parse_name<CellKind>("border"));
}

TEST(PavingJson, RoundTripsBitForBit) {
  for (const int cables : {6, 8}) {
    SCOPED_TRACE(std::to_string(cables) + " cables");
    const Paving p = Synthetic(cables).quadtree();
    ASSERT_GT(p.cells.size(), 200u);
    for (int kind = 0; kind < 3; ++kind) first(p, CellKind(kind));
    for (int r = 0; r < 2; ++r) first(p, CellKind::outside, r);
    for (int r = 0; r < 4; ++r) first(p, CellKind::undecided, r);
    const std::string text = to_json_text(p);
    const Paving q = paving_from_json_text(text);
    EXPECT_EQ(to_json_text(q), text);
    expect_same(p, q);
  }
}

TEST(PavingJson, DerivedWindowAndNoLimits) {
  Paving p = Synthetic(6, 3).grid(3, 2);
  p.window_source = WindowSource::derived;
  p.timings.clear();
  p.counts.clear();
  p.notes.clear();
  const Paving q = paving_from_json_text(to_json_text(p));
  expect_same(p, q);
  EXPECT_EQ(q.slice.L_max, 0.0);
  EXPECT_FALSE(q.slice.has_h);
}

TEST(PavingJson, RefusesDocumentsOutsideTheSchema) {
  const Paving p = Synthetic(6).quadtree();
  const json good = document(p);
  const std::size_t in = first(p, CellKind::inside), eq = first(p, CellKind::outside, int(OutsideReason::equilibrium)),
                    len = first(p, CellKind::outside, int(OutsideReason::length)), und = first(p, CellKind::undecided);
  const auto edit = [&](auto change) {
    json j = good;
    change(j);
    return j;
  };

  {  // not a paving at all
    json j = edit([](json& j) { j["schema"] = "catena-workspace-report/1"; });
    EXPECT_THROW(paving_from_json_text(j.dump()), std::runtime_error);
  }
  expect_refused(edit([](json& j) { j["extra"] = 1; }), "extra", "unknown field");
  expect_refused(edit([](json& j) { j.erase("min_cell"); }), "min_cell", "missing");
  expect_refused(edit([](json& j) { j["min_cell"] = 0.0; }), "min_cell", "positive");
  expect_refused(edit([](json& j) { j["cables"] = "six"; }), "cables", "integer");
  expect_refused(edit([](json& j) { j["cables"] = 5; }), "cables");
  expect_refused(edit([](json& j) { j["robot"] = 3; }), "robot", "string");
  expect_refused(edit([](json& j) { j["slice"].erase("T"); }), "slice.T", "missing");
  expect_refused(edit([](json& j) { j["slice"]["orientation"].erase(0); }), "slice.orientation", "expected 9");
  expect_refused(edit([](json& j) { j["window"].erase(3); }), "window", "expected 4");
  expect_refused(edit([](json& j) { j["window"][1] = -1.3; }), "window", "degenerate");
  expect_refused(edit([](json& j) { j["window"][2] = nullptr; }), "window[2]", "number");
  expect_refused(edit([](json& j) { j["window_source"] = "guessed"; }), "window_source", "derived, given");
  expect_refused(edit([](json& j) { j["areas"].erase("undecided"); }), "areas.undecided", "missing");
  expect_refused(edit([](json& j) { j["areas"]["inside"] = -1.0; }), "areas.inside");
  expect_refused(edit([](json& j) { j["timings"]["total"] = -1.0; }), "timings.total");
  expect_refused(edit([](json& j) { j["counts"]["cells"] = 1.5; }), "counts.cells", "integer");
  expect_refused(edit([](json& j) { j["notes"][0] = 1; }), "notes[0]", "string");
  expect_refused(edit([](json& j) { j["cells"] = json::object(); }), "cells", "array");

  // Any cell
  expect_refused(edit([&](json& j) { j["cells"][und] = 1; }), cell(und), "object");
  expect_refused(edit([&](json& j) { j["cells"][und]["kind"] = "border"; }), cell(und) + ".kind", "inside, outside, undecided");
  expect_refused(edit([&](json& j) { j["cells"][und].erase("kind"); }), cell(und) + ".kind", "missing");
  expect_refused(edit([&](json& j) { j["cells"][und].erase("box"); }), cell(und) + ".box", "missing");
  expect_refused(edit([&](json& j) { j["cells"][und]["box"].push_back(1.0); }), cell(und) + ".box", "expected 4");
  expect_refused(edit([&](json& j) { j["cells"][und]["box"][0] = "0"; }), cell(und) + ".box[0]", "number");
  expect_refused(edit([&](json& j) { j["cells"][und]["box"][0] = 1e5; }), cell(und) + ".box[0]");
  // Undecided
  expect_refused(edit([&](json& j) { j["cells"][und]["reason"] = "tired"; }), cell(und) + ".reason", "min-cell");
  expect_refused(edit([&](json& j) { j["cells"][und].erase("reason"); }), cell(und) + ".reason", "missing");
  expect_refused(edit([&](json& j) { j["cells"][und]["inside"] = good["cells"][in]["inside"]; }), cell(und) + ".inside",
                 "unknown field");
  // Inside
  const std::string f = cell(in) + ".inside";
  expect_refused(edit([&](json& j) { j["cells"][in].erase("inside"); }), f, "missing");
  expect_refused(edit([&](json& j) { j["cells"][in]["reason"] = "min-cell"; }), cell(in) + ".reason", "unknown field");
  expect_refused(edit([&](json& j) { j["cells"][in]["inside"]["extra"] = 0; }), f + ".extra", "unknown field");
  for (const char* key : {"u", "du_dx", "du_dy", "du_dxx", "du_dxy", "du_dyy", "radius"}) {
    expect_refused(edit([&](json& j) { j["cells"][in]["inside"][key].erase(17); }), f + "." + key, "17 numbers, expected 18");
    expect_refused(edit([&](json& j) { j["cells"][in]["inside"][key][3] = nullptr; }), f + "." + key + "[3]", "number");
    expect_refused(edit([&](json& j) { j["cells"][in]["inside"].erase(key); }), f + "." + key, "missing");
  }
  expect_refused(edit([&](json& j) { j["cells"][in]["inside"]["radius"][4] = 0.0; }), f + ".radius[4]", "positive");
  expect_refused(edit([&](json& j) { j["cells"][in]["inside"]["radius"][4] = -1e-6; }), f + ".radius[4]");
  expect_refused(edit([&](json& j) { j["cells"][in]["inside"]["u"][0] = 1e300; }), f + ".u[0]");
  expect_refused(edit([&](json& j) { j["cells"][in]["inside"]["sheet"] = 2; }), f + ".sheet");
  expect_refused(edit([&](json& j) { j["cells"][in]["inside"]["sheet"] = 0; }), f + ".sheet", "6 cables");
  expect_refused(edit([&](json& j) { j["cells"][in]["inside"]["sheet"] = 1.0; }), f + ".sheet", "integer");
  expect_refused(edit([&](json& j) { j["cells"][in]["inside"]["fixed"] = {3}; }), f + ".fixed", "expected 0");
  // Outside
  const std::string o = cell(eq) + ".outside", ol = cell(len) + ".outside";
  expect_refused(edit([&](json& j) { j["cells"][eq]["outside"]["reason"] = "gravity"; }), o + ".reason", "equilibrium, length");
  expect_refused(edit([&](json& j) { j["cells"][eq]["outside"]["y"].erase(5); }), o + ".y", "5 numbers, expected 6");
  expect_refused(edit([&](json& j) { j["cells"][eq]["outside"]["y"] = {0.0, 0.0, 0.0, 0.0, 0.0, -0.0}; }), o + ".y", "zero");
  expect_refused(edit([&](json& j) { j["cells"][eq]["outside"]["y"][2] = true; }), o + ".y[2]", "number");
  expect_refused(edit([&](json& j) { j["cells"][eq]["outside"]["cable"] = 1; }), o + ".cable", "unknown field");
  expect_refused(edit([&](json& j) { j["cells"][len]["outside"]["cable"] = 0; }), ol + ".cable", "1..6");
  expect_refused(edit([&](json& j) { j["cells"][len]["outside"]["cable"] = 7; }), ol + ".cable", "1..6");
  expect_refused(edit([&](json& j) { j["cells"][len]["outside"].erase("cable"); }), ol + ".cable", "missing");
  expect_refused(edit([&](json& j) { j["cells"][len]["outside"]["y"] = {1, 0, 0, 0, 0, 0}; }), ol + ".y", "unknown field");
}

// Non-finite numbers have no JSON form: the writer writes NaN and infinities as null, which the
// reader refuses where a number belongs; a literal too large for a double is not valid JSON.
TEST(PavingJson, RefusesNonFiniteNumbers) {
  Paving p = Synthetic(6).quadtree();
  const std::size_t in = first(p, CellKind::inside), eq = first(p, CellKind::outside, int(OutsideReason::equilibrium));
  p.cells[in].inside.radius[2] = std::numeric_limits<double>::quiet_NaN();
  p.cells[eq].outside.y[4] = std::numeric_limits<double>::infinity();
  expect_refused(document(p), cell(in) + ".inside.radius[2]", "must be a number");
  p.cells[in].inside.radius[2] = 1e-6;
  expect_refused(document(p), cell(eq) + ".outside.y[4]", "must be a number");
  p.min_cell = -std::numeric_limits<double>::infinity();
  expect_refused(document(p), "min_cell", "must be a number");

  std::string text = to_json_text(Synthetic(6).quadtree());
  const std::string key = "\"min_cell\": ";
  const std::size_t at = text.find(key) + key.size();
  text.replace(at, text.find(',', at) - at, "1e999");
  try {
    paving_from_json_text(text);
    ADD_FAILURE() << "1e999 accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("1e999"), std::string::npos) << e.what();
  }
}

TEST(PavingJson, RefusesCertificatesOfTheWrongShapeForEightCables) {
  const Paving p = Synthetic(8).quadtree();
  const json good = document(p);
  const std::size_t in = first(p, CellKind::inside);
  const std::string f = cell(in) + ".inside";
  const auto edit = [&](auto change) {
    json j = good;
    change(j["cells"][in]["inside"]);
    return j;
  };
  ASSERT_EQ(good["cells"][in]["inside"]["fixed"], json({2, 4}));
  expect_refused(edit([](json& c) { c["fixed"] = {4, 2}; }), f + ".fixed[1]", "increasing");
  expect_refused(edit([](json& c) { c["fixed"] = {2, 2}; }), f + ".fixed[1]", "distinct");
  expect_refused(edit([](json& c) { c["fixed"] = {2, 9}; }), f + ".fixed[1]", "1..8");
  expect_refused(edit([](json& c) { c["fixed"] = {0, 2}; }), f + ".fixed[0]", "1..8");
  expect_refused(edit([](json& c) { c["fixed"] = {2}; }), f + ".fixed", "expected 2");
  expect_refused(edit([](json& c) { c["L0"].erase(1); }), f + ".L0", "1 numbers, expected 2");
  expect_refused(edit([](json& c) { c["L0"][0] = 0.0; }), f + ".L0[0]", "positive");
  expect_refused(edit([](json& c) { c["radius"].push_back(1e-6); }), f + ".radius", "23 numbers, expected 22");
  expect_refused(edit([](json& c) { c["sheet"] = 1; }), f + ".sheet", "more than 6 cables");
}

TEST(PavingJson, RefusesCellsThatDoNotTileTheWindow) {
  const Paving p = Synthetic(6).quadtree();
  const json good = document(p);
  const std::size_t n = p.cells.size();

  {  // two cells overlap: one given twice
    json j = good;
    j["cells"].push_back(good["cells"][10]);
    expect_refused(j, cell(n) + ".box", "overlaps " + cell(10));
  }
  {  // a gap: one cell removed (with the areas it leaves, so only the tiling fails)
    Paving q = p;
    const Cell gone = q.cells[17];
    q.cells.erase(q.cells.begin() + 17);
    (gone.kind == CellKind::inside ? q.inside_area : gone.kind == CellKind::outside ? q.outside_area : q.undecided_area) -=
        gone.area();
    expect_refused(document(q), "cells", "do not tile");
  }
  {  // a cell moved by 1 cm to the right, away from the window's right side
    std::size_t k = 0;
    while (p.cells[k].x1 + 0.01 > p.window[1]) ++k;
    json j = good;
    j["cells"][k]["box"][0] = p.cells[k].x0 + 0.01;
    j["cells"][k]["box"][1] = p.cells[k].x1 + 0.01;
    try {  // the field named is the later of the two cells that overlap, k or its neighbour
      paving_from_json_text(j.dump());
      ADD_FAILURE() << "a moved cell accepted";
    } catch (const std::runtime_error& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("overlaps"), std::string::npos) << m;
      EXPECT_NE(m.find(cell(k)), std::string::npos) << m;
    }
  }
  {  // ... and up, out of the window
    std::size_t k = 0;
    while (p.cells[k].y1 != p.window[3]) ++k;
    json j = good;
    j["cells"][k]["box"][2] = p.cells[k].y0 + 0.01;
    j["cells"][k]["box"][3] = p.cells[k].y1 + 0.01;
    expect_refused(j, cell(k) + ".box", "leaves the window");
  }
  {  // a degenerate cell
    json j = good;
    j["cells"][5]["box"][1] = p.cells[5].x0;
    expect_refused(j, cell(5) + ".box", "degenerate");
  }
  {  // a cell split in two halves that overlap by 1e-9 m
    Paving q = p;
    Cell a = q.cells[3], b = a;
    a.x1 = 0.5 * (a.x0 + a.x1) + 1e-9;
    b.x0 = 0.5 * (b.x0 + b.x1);
    q.cells[3] = a;
    q.cells.push_back(b);
    expect_refused(document(q), cell(q.cells.size() - 1) + ".box", "overlaps " + cell(3));
  }
  {  // the stated areas are not the cells' sums
    for (const char* kind : {"inside", "outside", "undecided"}) {
      json j = good;
      j["areas"][kind] = j["areas"][kind].get<double>() * (1 + 1e-8);
      expect_refused(j, std::string("areas.") + kind, "its cells sum to");
    }
    json j = good;  // within the tolerance
    j["areas"]["inside"] = j["areas"]["inside"].get<double>() * (1 + 1e-12);
    EXPECT_NO_THROW(paving_from_json_text(j.dump()));
  }
}

// Random edits of a document's bytes are read or refused with std::runtime_error: no other
// exception (nlohmann's own, std::out_of_range) escapes the reader.
TEST(PavingJson, EditedBytesAreReadOrRefused) {
  const std::string good = to_json_text(Synthetic(8, 5).grid(3, 2));
  std::mt19937_64 rng(99);
  const std::string alphabet = "{}[],:\"0123456789.-+eE aznul";
  int refused = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    std::string text = good;
    for (int edits = 1 + int(rng() % 3); edits > 0; --edits) {
      const std::size_t at = rng() % text.size();
      if (rng() % 4 == 0) text.erase(at, 1);
      else text[at] = alphabet[rng() % alphabet.size()];
    }
    try {
      paving_from_json_text(text);
    } catch (const std::runtime_error&) {
      ++refused;
    }
  }
  EXPECT_GT(refused, 1500);  // the others mostly changed a digit of a certificate: a valid paving
}

// 10^5 cells (a third inside: 18 numbers x 4 each) written and read back, and one overlap among
// them found. No time is asserted: the run shows the reader is O(n log n) in practice.
TEST(PavingJson, HundredThousandCells) {
  const Paving p = Synthetic(6, 11).grid(400, 250);
  ASSERT_EQ(p.cells.size(), 100000u);
  const std::string text = to_json_text(p);
  std::printf("10^5 cells: %zu bytes\n", text.size());
  const Paving q = paving_from_json_text(text);
  ASSERT_EQ(q.cells.size(), p.cells.size());
  EXPECT_TRUE(same(q.cells.back().y1, p.window[3]));
  expect_same(p, q);

  Paving r = p;
  r.cells[54321].y1 = r.cells[54322].y0 + 1e-7;  // over its neighbour above by 1e-7 m
  r.undecided_area = r.inside_area = r.outside_area = 0;  // never reached: the overlap comes first
  try {
    paving_from_json_text(to_json_text(r));
    ADD_FAILURE() << "an overlap among 10^5 cells accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("overlaps"), std::string::npos) << e.what();
  }
}

}  // namespace
