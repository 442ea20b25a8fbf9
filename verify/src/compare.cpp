#include "catena/verify/compare.hpp"
#include "catena/verify/json.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

namespace catena::verify {

namespace {

using P2 = std::array<double, 2>;

double point_segment(const P2& p, const P2& a, const P2& b) {
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double l2 = dx * dx + dy * dy;
  double t = l2 > 0.0 ? ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p[0] - (a[0] + t * dx), p[1] - (a[1] + t * dy));
}

double point_polyline(const P2& p, const std::vector<P2>& b) {
  if (b.size() == 1) return std::hypot(p[0] - b[0][0], p[1] - b[0][1]);
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + 1 < b.size(); ++k) d = std::min(d, point_segment(p, b[k], b[k + 1]));
  return d;
}

double directed(const std::vector<P2>& a, const std::vector<P2>& b) {
  double h = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    h = std::max(h, point_polyline(a[k], b));
    if (k + 1 < a.size())
      h = std::max(h, point_polyline({0.5 * (a[k][0] + a[k + 1][0]), 0.5 * (a[k][1] + a[k + 1][1])}, b));
  }
  return h;
}

// The arc's branch and leading constraints, in (kind, cable) order: three leading cables of an
// 8-cable arc may be listed in any order.
std::string key_of(const workspace::Arc& a) {
  std::string k = "branch " + std::to_string(a.branch);
  std::vector<workspace::Leading> leading = a.leading;
  std::sort(leading.begin(), leading.end(), [](const workspace::Leading& x, const workspace::Leading& y) {
    const std::string kx = workspace::to_string(x.kind), ky = workspace::to_string(y.kind);
    return kx != ky ? kx < ky : x.cable < y.cable;
  });
  for (const auto& l : leading) {
    k += ' ';
    k += workspace::to_string(l.kind);
    if (l.kind != workspace::ConstraintKind::singular) {
      k += ' ';
      k += std::to_string(l.cable);
    }
  }
  return k;
}

std::vector<P2> polyline(const workspace::Arc& a) {
  std::vector<P2> p;
  for (const auto& v : a.vertices) p.push_back({v.x, v.y});
  return p;
}

}  // namespace

double polyline_hausdorff(const std::vector<P2>& a, const std::vector<P2>& b) {
  if (a.empty() || b.empty()) return std::numeric_limits<double>::infinity();
  return std::max(directed(a, b), directed(b, a));
}

Comparison compare_reports(const workspace::Report& A, const workspace::Report& B) {
  Comparison c;
  std::map<std::string, std::vector<const workspace::Arc*>> ka, kb;
  for (const auto& a : A.arcs) ka[key_of(a)].push_back(&a);
  for (const auto& b : B.arcs) kb[key_of(b)].push_back(&b);
  std::set<std::string> keys;
  for (const auto& [k, v] : ka) keys.insert(k);
  for (const auto& [k, v] : kb) keys.insert(k);
  for (const std::string& k : keys) {
    std::vector<const workspace::Arc*> la = ka[k], lb = kb[k];
    // Greedy pairing by distance.
    while (!la.empty() && !lb.empty()) {
      double best = std::numeric_limits<double>::infinity();
      std::size_t bi = 0, bj = 0;
      for (std::size_t i = 0; i < la.size(); ++i)
        for (std::size_t j = 0; j < lb.size(); ++j) {
          const double h = polyline_hausdorff(polyline(*la[i]), polyline(*lb[j]));
          if (h < best || (bi == 0 && bj == 0 && i == 0 && j == 0)) best = h, bi = i, bj = j;
        }
      c.matched.push_back({k, la[bi]->id, lb[bj]->id, best, int(la[bi]->vertices.size()), int(lb[bj]->vertices.size())});
      if (std::isfinite(best)) c.max_hausdorff = std::max(c.max_hausdorff, best);
      la.erase(la.begin() + long(bi));
      lb.erase(lb.begin() + long(bj));
    }
    for (const auto* a : la) c.only_a.push_back({k, a->id});
    for (const auto* b : lb) c.only_b.push_back({k, b->id});
  }
  std::set<int> ba, bb;
  for (const auto& a : A.arcs) ba.insert(a.branch);
  for (const auto& b : B.arcs) bb.insert(b.branch);
  for (int x : ba)
    if (!bb.count(x)) c.branches_only_a.push_back(x);
  for (int x : bb)
    if (!ba.count(x)) c.branches_only_b.push_back(x);
  c.area_a = A.union_area;
  c.area_b = B.union_area;
  std::map<int, std::pair<double, double>> area;
  for (const auto& r : A.regions) area[r.branch].first += r.area;
  for (const auto& r : B.regions) area[r.branch].second += r.area;
  for (const auto& [br, v] : area) c.branch_area.push_back({br, v.first, v.second});
  auto count = [](const workspace::Report& r, const std::string& name) -> long {
    if (name == "arcs") return long(r.arcs.size());
    if (name == "end_points") return long(r.end_points.size());
    if (name == "crossings") return long(r.crossings.size());
    if (name == "singular_points") return long(r.singular_points.size());
    if (name == "regions") return long(r.regions.size());
    long v = 0;
    for (const auto& a : r.arcs) v += long(a.vertices.size());
    return v;
  };
  for (const char* n : {"arcs", "vertices", "end_points", "crossings", "singular_points", "regions"})
    c.counts.push_back({n, count(A, n), count(B, n)});
  return c;
}

nlohmann::json to_json(const Comparison& c) {
  using nlohmann::json;
  auto num = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
  json m = json::array();
  for (const auto& x : c.matched)
    m.push_back({{"key", x.key}, {"arc_a", x.arc_a}, {"arc_b", x.arc_b}, {"hausdorff", num(x.hausdorff)},
                 {"vertices_a", x.vertices_a}, {"vertices_b", x.vertices_b}});
  auto only = [](const std::vector<std::pair<std::string, int>>& v) {
    json a = json::array();
    for (const auto& [k, id] : v) a.push_back({{"key", k}, {"arc", id}});
    return a;
  };
  json areas = json::array();
  for (const auto& [br, a, b] : c.branch_area) areas.push_back({{"branch", br}, {"a", a}, {"b", b}, {"difference", b - a}});
  json counts = json::object();
  for (const auto& [n, a, b] : c.counts) counts[n] = {{"a", a}, {"b", b}, {"difference", b - a}};
  return {{"matched", m},
          {"only_a", only(c.only_a)},
          {"only_b", only(c.only_b)},
          {"branches_only_a", c.branches_only_a},
          {"branches_only_b", c.branches_only_b},
          {"area", {{"a", c.area_a}, {"b", c.area_b}, {"difference", c.area_b - c.area_a},
                    {"relative", c.area_a > 0.0 ? json((c.area_b - c.area_a) / c.area_a) : json(nullptr)},
                    {"by_branch", areas}}},
          {"counts", counts},
          {"max_hausdorff", c.max_hausdorff}};
}

}  // namespace catena::verify
