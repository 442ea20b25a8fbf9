#include "catena/workspace/regions.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>

namespace catena::workspace {

namespace {

double rel_distance(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0.0;
  for (std::size_t k = 0; k < a.size() && k < b.size(); ++k)
    d = std::max(d, std::fabs(a[k] - b[k]) / std::max({std::fabs(a[k]), std::fabs(b[k]), 1.0}));
  return d;
}

int root(std::vector<int>& p, int a) {
  while (p[a] != a) a = p[a] = p[p[a]];
  return a;
}

using Edge = std::pair<P2, P2>;

}  // namespace

RegionOutput build_regions(const RegionInput& in) {
  RegionOutput out;
  const std::vector<Face> faces = arrangement_faces(in.curves, in.snap);
  out.faces = long(faces.size());
  const int nf = int(faces.size());
  std::vector<std::optional<P2>> inner(nf);
  std::vector<std::vector<std::vector<double>>> sols(nf);
  std::vector<char> reached(nf, 0);  // some continuation got to the interior point

#pragma omp parallel for schedule(dynamic) num_threads(std::max(1, in.threads))
  for (int f = 0; f < nf; ++f) {
    inner[f] = interior_point(faces[f]);
    if (!inner[f]) continue;
    const P2 p = *inner[f];
    for (int c : faces[f].curves) {
      // The vertex of curve c nearest to p.
      const Polyline& pl = in.curves[c];
      std::size_t best = 0;
      double bd = 1e300;
      for (std::size_t k = 0; k < pl.size(); ++k) {
        const double d = std::hypot(pl[k][0] - p[0], pl[k][1] - p[1]);
        if (d < bd) bd = d, best = k;
      }
      std::vector<std::vector<double>> starts{in.q[c][best]};
      if (c < int(in.singular.size()) && in.singular[c] && in.fold_seeds) starts = in.fold_seeds(in.q[c][best]);
      for (const auto& q0 : starts) {
        std::vector<double> q;
        if (!in.ik_from(pl[best][0], pl[best][1], q0, p[0], p[1], q)) continue;
        reached[f] = 1;
        if (!in.feasible(p[0], p[1], q)) continue;
        bool dup = false;
        for (const auto& s : sols[f]) dup = dup || rel_distance(s, q) < 1e-6;
        if (!dup) sols[f].push_back(q);
      }
    }
  }

  // Nodes (face, solution); union across shared edges when the solution continues.
  std::vector<int> base(nf + 1, 0);
  for (int f = 0; f < nf; ++f) base[f + 1] = base[f] + int(sols[f].size());
  std::vector<int> parent(base[nf]);
  std::iota(parent.begin(), parent.end(), 0);
  std::map<Edge, std::vector<int>> edge_faces;
  for (int f = 0; f < nf; ++f) {
    const Polyline& pg = faces[f].polygon;
    for (std::size_t k = 0; k < pg.size(); ++k) {
      const P2 a = pg[k], b = pg[(k + 1) % pg.size()];
      edge_faces[std::minmax(a, b)].push_back(f);
    }
  }
  std::map<Edge, int> edge_curve;  // directed boundary edge of a face -> its curve
  for (int f = 0; f < nf; ++f) {
    const Polyline& pg = faces[f].polygon;
    for (std::size_t k = 0; k < pg.size(); ++k) edge_curve[{pg[k], pg[(k + 1) % pg.size()]}] = faces[f].edge_curve[k];
  }
  auto is_singular = [&](const Edge& e) {
    auto it = edge_curve.find(e);
    if (it == edge_curve.end()) it = edge_curve.find({e.second, e.first});
    return it != edge_curve.end() && it->second < int(in.singular.size()) && in.singular[it->second];
  };
  // The edges two faces share, longest first. Sheets are not continued across a singular curve
  // (they end there), and several edges are tried: the midpoint of a short one can sit in a corner
  // where an arc touches the fold, thinner than the continuation resolves.
  std::map<std::pair<int, int>, std::vector<std::pair<double, Edge>>> shared;
  for (const auto& [e, fs] : edge_faces)
    for (std::size_t i = 0; i < fs.size(); ++i)
      for (std::size_t j = i + 1; j < fs.size(); ++j)
        if (fs[i] != fs[j] && !is_singular(e))
          shared[std::minmax(fs[i], fs[j])].push_back(
              {std::hypot(e.second[0] - e.first[0], e.second[1] - e.first[1]), e});
  std::vector<std::vector<int>> signs(nf);
  if (in.sheet_sign)
    for (int f = 0; f < nf; ++f)
      for (const auto& q : sols[f]) signs[f].push_back(in.sheet_sign((*inner[f])[0], (*inner[f])[1], q));
  for (auto& [fg, es] : shared) {
    std::sort(es.begin(), es.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    if (es.size() > 6) es.resize(6);
    // Both ways: the path from the interior point of one face may leave the sheet where the
    // other's does not.
    for (const auto& [f, g] : {fg, std::pair{fg.second, fg.first}}) {
      if (!inner[f] || !inner[g] || sols[f].empty() || sols[g].empty()) continue;
      for (int s = 0; s < int(sols[f].size()); ++s)
        for (const auto& [len, e] : es) {
          const P2 m{0.5 * (e.first[0] + e.second[0]), 0.5 * (e.first[1] + e.second[1])};
          std::vector<double> qm, qg;
          if (!in.ik_from((*inner[f])[0], (*inner[f])[1], sols[f][s], m[0], m[1], qm)) continue;
          int match = -1;
          if (in.ik_from(m[0], m[1], qm, (*inner[g])[0], (*inner[g])[1], qg)) {
            for (int t = 0; t < int(sols[g].size()); ++t)
              if (rel_distance(qg, sols[g][t]) < 1e-5) match = t;
          } else if (in.sheet_sign) {
            // The straight path into g left the sheet (it can cross the fold outside the
            // workspace): the solution of g on the same side of the fold, when g has one only.
            const int sg = in.sheet_sign(m[0], m[1], qm);
            int count = 0;
            for (int t = 0; t < int(sols[g].size()); ++t)
              if (signs[g][t] == sg) match = t, ++count;
            if (count != 1) match = -1;
          }
          if (match < 0) continue;
          parent[root(parent, base[f] + s)] = root(parent, base[g] + match);
          break;
        }
    }
  }

  // Each component: its faces, and the boundary of their union.
  std::map<int, std::vector<int>> comp_faces;
  for (int f = 0; f < nf; ++f) {
    if (inner[f] && !reached[f]) {
      ++out.unreached;
      out.unreached_area += faces[f].area;
    }
    if (!sols[f].empty()) out.union_area += faces[f].area;
    std::set<int> roots;
    for (int s = 0; s < int(sols[f].size()); ++s) roots.insert(root(parent, base[f] + s));
    for (int r : roots) comp_faces[r].push_back(f);
  }
  int sheet = 0;
  for (const auto& [r, fs] : comp_faces) {
    std::set<Edge> directed;
    double area = 0.0;
    std::set<int> arcs;
    std::vector<Polyline> holes_inside;
    for (int f : fs) {
      area += faces[f].area;
      const Polyline& pg = faces[f].polygon;
      for (std::size_t k = 0; k < pg.size(); ++k) {
        const Edge e{pg[k], pg[(k + 1) % pg.size()]};
        const Edge rev{e.second, e.first};
        if (directed.count(rev)) directed.erase(rev);
        else directed.insert(e);
      }
      for (const Polyline& h : faces[f].holes) holes_inside.push_back(h);
    }
    // The arcs its border runs along: the edges left once shared edges cancel.
    for (const Edge& e : directed) arcs.insert(in.curve_arc[edge_curve.at(e)]);
    std::multimap<P2, P2> from;
    for (const Edge& e : directed) from.insert({e.first, e.second});
    std::vector<Polyline> loops;
    while (!from.empty()) {
      auto it = from.begin();
      const P2 start = it->first;
      Polyline loop{start};
      P2 cur = it->second;
      from.erase(it);
      while (cur != start) {
        loop.push_back(cur);
        auto nx = from.find(cur);
        if (nx == from.end()) break;
        cur = nx->second;
        from.erase(nx);
      }
      loops.push_back(loop);
    }
    std::sort(loops.begin(), loops.end(), [](auto& a, auto& b) { return signed_area(a) > signed_area(b); });
    Region reg;
    reg.id = int(out.regions.size());
    reg.branch = sheet++;
    reg.area = area;
    reg.arcs.assign(arcs.begin(), arcs.end());
    bool first = true;
    for (const Polyline& l : loops) {
      if (signed_area(l) > 0 && first) {
        reg.polygon = l;
        first = false;
      } else if (signed_area(l) < 0) {
        reg.holes.push_back(l);
      } else if (signed_area(l) > 0) {
        // A second outer loop (faces meeting at a point): its own entry of the same sheet.
        Region extra;
        extra.id = -1;
        extra.branch = reg.branch;
        extra.polygon = l;
        extra.area = signed_area(l);
        reg.area -= extra.area;
        out.regions.push_back(extra);
      }
    }
    for (const Polyline& h : holes_inside) reg.holes.push_back(h);
    out.regions.push_back(reg);
  }
  for (int k = 0; k < int(out.regions.size()); ++k) out.regions[k].id = k;
  return out;
}

}  // namespace catena::workspace
