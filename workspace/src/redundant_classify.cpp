#include "redundant_classify.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "catena/workspace/geometry.hpp"

namespace catena::workspace::detail {

BorderRole ArcRole::role() const {
  const double total = outer + interior + outside;
  if (total <= 0.0) return BorderRole::none;
  if (outer >= 0.95 * total) return BorderRole::outer;
  if (interior >= 0.95 * total) return BorderRole::interior;
  if (outside >= 0.95 * total) return BorderRole::outside;
  return BorderRole::mixed;
}

namespace {

// An undirected edge, by its end-points rounded to the snap grid.
using EdgeKey = std::tuple<long long, long long, long long, long long>;

EdgeKey edge_key(const P2& a, const P2& b, double snap) {
  auto r = [&](double v) { return (long long)std::llround(v / snap); };
  std::tuple<long long, long long> u{r(a[0]), r(a[1])}, w{r(b[0]), r(b[1])};
  if (w < u) std::swap(u, w);
  return {std::get<0>(u), std::get<1>(u), std::get<0>(w), std::get<1>(w)};
}

// A stationary piece traced from both of its ends (one stopped short of the event that linked
// the other) lies twice in the arrangement: overlapping polylines make slivers without interior
// points. The copy whose vertices mostly lie on another piece of the same cables, and which has fewer
// vertices (or the later one), is left out of the arrangement (it stays in the report, role
// "none").
void drop_repeated_pieces(const Report& rep, std::vector<Polyline>& curves) {
  auto cables = [&](const Arc& a) {
    std::vector<int> c;
    for (const Leading& l : a.leading) c.push_back(l.cable);
    std::sort(c.begin(), c.end());
    return c;
  };
  // Most of p on q (a copy that stopped past the event may overshoot q's end by a step).
  auto on = [&](const Polyline& p, const Polyline& q) {
    std::size_t hits = 0;
    for (const P2& v : p) {
      double d = INFINITY;
      for (std::size_t k = 0; k + 1 < q.size(); ++k) d = std::min(d, distance_to_segment(v, q[k], q[k + 1]));
      hits += d < 1e-3;
    }
    return hits >= 3 && double(hits) >= 0.6 * double(p.size());
  };
  for (std::size_t a = 0; a < rep.arcs.size(); ++a) {
    if (int(rep.arcs[a].leading.size()) >= rep.cables - 5 || curves[a].size() < 2) continue;
    for (std::size_t b = 0; b < rep.arcs.size(); ++b) {
      if (b == a || rep.arcs[b].leading.size() != rep.arcs[a].leading.size() || curves[b].size() < 2) continue;
      if (cables(rep.arcs[a]) != cables(rep.arcs[b]) || !on(curves[a], curves[b])) continue;
      if (curves[a].size() < curves[b].size() || (curves[a].size() == curves[b].size() && a > b)) {
        curves[a].clear();
        break;
      }
    }
  }
}

// A stationary piece (fewer than n - 5 leading cables) starts or ends on another arc at a
// refined event point, which lies on that arc's curve but not on its polyline (off by the chord's
// sagitta, and the two curves are tangent there: the border is C1). Insert the end into the
// other polyline, so that the arrangement connects them exactly.
void snap_piece_ends(const Report& rep, std::vector<Polyline>& curves) {
  struct Insert {
    int curve, segment;
    double t;
    P2 p;
  };
  auto cables = [&](const Arc& a) {
    std::vector<int> c;
    for (const Leading& l : a.leading) c.push_back(l.cable);
    std::sort(c.begin(), c.end());
    return c;
  };
  std::vector<Insert> ins;
  for (std::size_t a = 0; a < rep.arcs.size(); ++a) {
    if (int(rep.arcs[a].leading.size()) >= rep.cables - 5 || curves[a].size() < 2) continue;
    const std::vector<int> mine = cables(rep.arcs[a]);
    for (const P2& p : {curves[a].front(), curves[a].back()}) {
      double best = INFINITY;
      Insert bi{-1, -1, 0.0, p};
      bool shared = false;
      for (std::size_t c = 0; c < curves.size() && !shared; ++c) {
        if (c == a) continue;
        // The curve it meets has its cables and one more (a chord's sagitta away, up to a few mm
        // with --float steps); a vertex shared exactly (the next piece) needs nothing.
        const std::vector<int> theirs = cables(rep.arcs[c]);
        const bool superset = theirs.size() == mine.size() + 1 &&
                              std::includes(theirs.begin(), theirs.end(), mine.begin(), mine.end());
        const Polyline& q = curves[c];
        for (std::size_t k = 0; k < q.size(); ++k) {
          if (std::hypot(q[k][0] - p[0], q[k][1] - p[1]) < 1e-12) shared = true;
          if (k + 1 >= q.size() || !superset) continue;
          const double d = distance_to_segment(p, q[k], q[k + 1]);
          if (d < best) {
            const double dx = q[k + 1][0] - q[k][0], dy = q[k + 1][1] - q[k][1], l2 = dx * dx + dy * dy;
            best = d;
            bi = {int(c), int(k), l2 > 0 ? ((p[0] - q[k][0]) * dx + (p[1] - q[k][1]) * dy) / l2 : 0.0, p};
          }
        }
      }
      if (!shared && bi.curve >= 0 && best < 1e-2) ins.push_back(bi);
    }
  }
  std::sort(ins.begin(), ins.end(), [](const Insert& u, const Insert& v) {
    return std::tie(u.curve, u.segment, u.t) > std::tie(v.curve, v.segment, v.t);  // from the back
  });
  for (const Insert& i : ins) {
    Polyline& q = curves[i.curve];
    if (i.t <= 0.0) {
      q.insert(q.begin() + i.segment, i.p);  // before the segment's first point
    } else if (i.t >= 1.0) {
      q.insert(q.begin() + i.segment + 2, i.p);
    } else {
      q.insert(q.begin() + i.segment + 1, i.p);
    }
  }
}

}  // namespace

ClassifyOutput classify_arcs(const ClassifyInput& in, Report& rep) {
  ClassifyOutput out;
  out.arcs.resize(rep.arcs.size());
  std::vector<Polyline> curves;
  for (const Arc& a : rep.arcs) {
    Polyline p;
    for (const Vertex& v : a.vertices) p.push_back({v.x, v.y});
    // Arcs that stop at a bound end near, not on, the arc they meet: overshoot a little.
    auto extend = [&](bool at_end) {
      if (p.size() < 2) return;
      const P2 a0 = at_end ? p[p.size() - 2] : p[1];
      P2& b0 = at_end ? p.back() : p.front();
      const P2 t = unit_tangent(a0, b0);
      b0 = {b0[0] + 1e-3 * t[0], b0[1] + 1e-3 * t[1]};
    };
    if (a.stop_forward.kind == StopKind::bound || a.stop_forward.kind == StopKind::singular) extend(true);
    if (a.stop_backward.kind == StopKind::bound || a.stop_backward.kind == StopKind::singular) extend(false);
    curves.push_back(p);
  }
  drop_repeated_pieces(rep, curves);
  snap_piece_ends(rep, curves);
  const double snap = 1e-7;
  const std::vector<Face> faces = arrangement_faces(curves, snap);
  out.faces = long(faces.size());
  std::vector<int> inside(faces.size(), 0);  // 1 inside, 0 outside, -1 undecided
  for (std::size_t f = 0; f < faces.size(); ++f) {
    auto p = interior_point(faces[f]);
    if (!p) {  // a thin face: try the mean of its vertices
      P2 c{0.0, 0.0};
      for (const P2& v : faces[f].polygon) c = {c[0] + v[0], c[1] + v[1]};
      const double k = double(faces[f].polygon.size());
      c = {c[0] / k, c[1] / k};
      if (k > 0 && point_in_polygon(faces[f].polygon, c)) p = c;
    }
    if (!p) {
      inside[f] = -1;
      ++out.faces_without_point;
      continue;
    }
    if (in.inside_witness && in.inside_witness((*p)[0], (*p)[1])) {
      inside[f] = 1;
      ++out.faces_by_witness;
      continue;
    }
    const double m = in.margin((*p)[0], (*p)[1]);
    inside[f] = std::isnan(m) ? -1 : (m <= in.T ? 1 : 0);
  }
  // Edge -> the faces inside / undecided that it bounds.
  std::map<EdgeKey, std::pair<int, int>> sides;  // (inside count, undecided count)
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const Polyline& poly = faces[f].polygon;
    for (std::size_t k = 0; k < poly.size(); ++k) {
      const EdgeKey key = edge_key(poly[k], poly[(k + 1) % poly.size()], snap);
      auto& s = sides[key];
      if (inside[f] == 1) ++s.first;
      if (inside[f] == -1) ++s.second;
    }
    for (const Polyline& h : faces[f].holes)
      for (std::size_t k = 0; k < h.size(); ++k) {
        auto& s = sides[edge_key(h[k], h[(k + 1) % h.size()], snap)];
        if (inside[f] == 1) ++s.first;
        if (inside[f] == -1) ++s.second;
      }
  }
  // Each face edge belongs to one curve: attribute its length to that arc's role.
  std::map<EdgeKey, bool> counted;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const Face& fc = faces[f];
    for (std::size_t k = 0; k < fc.polygon.size() && k < fc.edge_curve.size(); ++k) {
      const P2& a = fc.polygon[k];
      const P2& b = fc.polygon[(k + 1) % fc.polygon.size()];
      const EdgeKey key = edge_key(a, b, snap);
      if (counted[key]) continue;
      counted[key] = true;
      const int c = fc.edge_curve[k];
      if (c < 0 || c >= int(out.arcs.size())) continue;
      const double len = std::hypot(b[0] - a[0], b[1] - a[1]);
      const auto [ins, und] = sides[key];
      if (und > 0) continue;
      if (ins == 1) out.arcs[c].outer += len;
      else if (ins >= 2) out.arcs[c].interior += len;
      else out.arcs[c].outside += len;
    }
  }
  rep.regions.clear();
  rep.union_area = 0.0;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    if (inside[f] == -1) ++out.faces_undecided;
    if (inside[f] != 1) continue;
    ++out.faces_inside;
    Region r;
    r.id = int(rep.regions.size());
    r.branch = 0;
    r.polygon = faces[f].polygon;
    r.holes = faces[f].holes;
    r.area = faces[f].area;
    r.arcs = faces[f].curves;
    rep.union_area += r.area;
    rep.regions.push_back(r);
  }
  return out;
}

}  // namespace catena::workspace::detail
