// The regions: each polygon is a chain of certified pieces of the arcs, its area is the
// polygon's, and every border arc bounds some region.
//
// A polygon edge is on the border when both its ends lie within h + snap of one certified piece,
// h the piece's certified Hausdorff bound: the capsule of radius h around the drawn segment is
// convex and holds the true curve of the piece, so the edge stays within 2 h + snap of it. The
// tracer's polygons are the faces of the arrangement of the arcs, with crossings and points
// refined on the true curve near folds (within h of their chord); snap is its merge distance.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <set>
#include <unordered_map>

#include "catena/interval/interval.hpp"
#include "whole.hpp"

namespace catena::verify::detail {

namespace {

using P = std::array<double, 2>;

double distance_to_segment(const P& p, const P& a, const P& b) {
  return detail::distance_to_segment(p[0], p[1], a[0], a[1], b[0], b[1]);
}

struct Piece {
  int arc = 0, k = 0;
  P a{}, b{};
  double h = -1.0;  // certified bound, -1: not certified
};

// The pieces, in a grid of square cells, each piece in every cell its capsule's box meets.
class PieceGrid {
 public:
  explicit PieceGrid(std::vector<Piece> pieces) : pieces_(std::move(pieces)) {
    std::vector<double> len;
    for (const Piece& p : pieces_) len.push_back(std::hypot(p.b[0] - p.a[0], p.b[1] - p.a[1]));
    std::sort(len.begin(), len.end());
    cell_ = len.empty() ? 1.0 : std::max(len[len.size() / 2], 1e-3);
    for (int i = 0; i < int(pieces_.size()); ++i) {
      const Piece& p = pieces_[i];
      const double r = std::max(p.h, 0.0) + kSnap;
      const long x0 = key(std::min(p.a[0], p.b[0]) - r), x1 = key(std::max(p.a[0], p.b[0]) + r);
      const long y0 = key(std::min(p.a[1], p.b[1]) - r), y1 = key(std::max(p.a[1], p.b[1]) + r);
      if ((x1 - x0 + 1) * (y1 - y0 + 1) > 4096) {  // a piece across the plane: kept aside
        wide_.push_back(i);
        continue;
      }
      for (long x = x0; x <= x1; ++x)
        for (long y = y0; y <= y1; ++y) cells_[cell(x, y)].push_back(i);
    }
  }
  // Pieces whose capsule (radius h + kSnap) may hold p.
  template <class F>
  void near(const P& p, const F& f) const {
    if (!std::isfinite(p[0]) || !std::isfinite(p[1])) return;
    const auto it = cells_.find(cell(key(p[0]), key(p[1])));
    if (it != cells_.end())
      for (int i : it->second) f(pieces_[i]);
    for (int i : wide_) f(pieces_[i]);
  }
  const std::vector<Piece>& pieces() const { return pieces_; }

 private:
  long key(double v) const { return long(std::floor(std::clamp(v / cell_, -1e15, 1e15))); }
  static long long cell(long x, long y) { return (static_cast<long long>(x) << 32) ^ static_cast<long long>(y & 0xffffffff); }
  std::vector<Piece> pieces_;
  std::vector<int> wide_;
  double cell_ = 1.0;
  std::unordered_map<long long, std::vector<int>> cells_;
};

bool in_capsule(const Piece& c, const P& p) {
  return c.h >= 0.0 && distance_to_segment(p, c.a, c.b) <= c.h + kSnap;
}

// The shoelace area of a closed polygon, enclosed.
Interval shoelace(const std::vector<std::array<double, 2>>& poly) {
  Interval s(0.0);
  for (std::size_t k = 0; k < poly.size(); ++k) {
    const auto& a = poly[k];
    const auto& b = poly[(k + 1) % poly.size()];
    s = s + Interval(a[0]) * Interval(b[1]) - Interval(b[0]) * Interval(a[1]);
  }
  return s * Interval(0.5);
}

std::string point_text(const P& p) {
  char b[64];
  std::snprintf(b, sizeof b, "(%.9g, %.9g)", p[0], p[1]);
  return b;
}

// The sign of the turn a -> b -> c (orientation of the triangle), +1, -1, or 0 when the interval
// enclosure of the cross product holds 0.
int orientation(const P& a, const P& b, const P& c) {
  const Interval o = (Interval(b[0]) - Interval(a[0])) * (Interval(c[1]) - Interval(a[1])) -
                     (Interval(b[1]) - Interval(a[1])) * (Interval(c[0]) - Interval(a[0]));
  return o.lo() > 0.0 ? 1 : o.hi() < 0.0 ? -1 : 0;
}

// The sign of (b - a) . (d - c), +1, -1, or 0 when the interval enclosure holds 0.
int dot_sign(const P& a, const P& b, const P& c, const P& d) {
  const Interval o = (Interval(b[0]) - Interval(a[0])) * (Interval(d[0]) - Interval(c[0])) +
                     (Interval(b[1]) - Interval(a[1])) * (Interval(d[1]) - Interval(c[1]));
  return o.lo() > 0.0 ? 1 : o.hi() < 0.0 ? -1 : 0;
}

// Segments [p, q] and [r, s] are proven disjoint: one of them lies strictly on one side of the
// other's line, or their boxes are apart.
bool apart(const P& p, const P& q, const P& r, const P& s) {
  if (std::max(p[0], q[0]) < std::min(r[0], s[0]) || std::max(r[0], s[0]) < std::min(p[0], q[0]) ||
      std::max(p[1], q[1]) < std::min(r[1], s[1]) || std::max(r[1], s[1]) < std::min(p[1], q[1]))
    return true;
  const int a = orientation(p, q, r), b = orientation(p, q, s);
  if (a != 0 && a == b) return true;
  const int c = orientation(r, s, p), d = orientation(r, s, q);
  return c != 0 && c == d;
}

struct Edge {
  P a, b;
  int loop, k;
};

// The loops of a region form simple closed curves that do not meet: no two edges cross or touch
// except consecutive ones at their common vertex (and edges through a vertex the loop visits
// twice, at exactly that vertex), and consecutive edges do not fold back on each other. Empty when
// proven; otherwise what was found (or could not be told apart).
std::string simple_loops(const std::vector<const std::vector<P>*>& loops) {
  std::vector<Edge> edges;
  for (int l = 0; l < int(loops.size()); ++l) {
    const auto& poly = *loops[l];
    for (int k = 0; k < int(poly.size()); ++k) edges.push_back({poly[k], poly[(k + 1) % poly.size()], l, k});
  }
  const auto name = [](const Edge& e) {
    return "edge " + std::to_string(e.k) + (e.loop == 0 ? "" : " of hole " + std::to_string(e.loop - 1));
  };
  for (int l = 0; l < int(loops.size()); ++l) {
    const auto& poly = *loops[l];
    const std::size_t n = poly.size();
    for (std::size_t k = 0; k < n; ++k) {
      const P& a = poly[(k + n - 1) % n];
      const P& b = poly[k];
      const P& c = poly[(k + 1) % n];
      if (a == b || b == c) return "vertex " + std::to_string(k) + (l == 0 ? "" : " of hole " + std::to_string(l - 1)) + " is repeated";
      if (orientation(a, b, c) == 0 && dot_sign(a, b, b, c) != 1)
        return "its loop turns back on itself at " + point_text(b);
    }
  }
  // Pairs of edges whose boxes share a cell of a grid (cell: the median edge length).
  std::vector<double> len;
  for (const Edge& e : edges) len.push_back(std::max(std::fabs(e.b[0] - e.a[0]), std::fabs(e.b[1] - e.a[1])));
  std::sort(len.begin(), len.end());
  const double cell = std::max(len[len.size() / 2], 1e-6);
  const auto key = [&](double v) { return long(std::floor(std::clamp(v / cell, -1e15, 1e15))); };
  std::unordered_map<long long, std::vector<int>> grid;
  for (int i = 0; i < int(edges.size()); ++i) {
    const Edge& e = edges[i];
    const long x0 = key(std::min(e.a[0], e.b[0])), x1 = key(std::max(e.a[0], e.b[0]));
    const long y0 = key(std::min(e.a[1], e.b[1])), y1 = key(std::max(e.a[1], e.b[1]));
    if ((x1 - x0 + 1) * (y1 - y0 + 1) > (1 << 20)) return name(e) + " spans too much of the plane to be checked";
    for (long x = x0; x <= x1; ++x)
      for (long y = y0; y <= y1; ++y) grid[(static_cast<long long>(x) << 32) ^ static_cast<long long>(y & 0xffffffff)].push_back(i);
  }
  std::set<std::pair<int, int>> seen;
  for (const auto& [c, ids] : grid)
    for (std::size_t u = 0; u < ids.size(); ++u)
      for (std::size_t v = u + 1; v < ids.size(); ++v) {
        const int i = std::min(ids[u], ids[v]), j = std::max(ids[u], ids[v]);
        const Edge &e = edges[i], &f = edges[j];
        const std::size_t n = loops[e.loop]->size();
        const bool consecutive = e.loop == f.loop && (f.k == e.k + 1 || (e.k == 0 && f.k + 1 == int(n)));
        if (consecutive || !seen.insert({i, j}).second) continue;
        if (apart(e.a, e.b, f.a, f.b)) continue;
        // A vertex the loops pass through twice (two faces of the region touching at a point):
        // the edges meet there and nowhere else.
        const P* shared = e.a == f.a || e.a == f.b ? &e.a : e.b == f.a || e.b == f.b ? &e.b : nullptr;
        if (shared) {
          const P& eo = shared == &e.a ? e.b : e.a;
          const P& fo = *shared == f.a ? f.b : f.a;
          // The two edges leave the common point in directions that are not the same.
          if (orientation(*shared, eo, fo) != 0) continue;
          if (dot_sign(*shared, eo, *shared, fo) == -1) continue;  // collinear, leaving in opposite directions
        }
        return name(e) + " and " + name(f) + " cross or touch near " + point_text(e.a);
      }
  return {};
}

// p lies strictly inside the closed polygon, proven (crossing number with interval orientations);
// nullopt when a test cannot tell.
std::optional<bool> inside(const P& p, const std::vector<P>& poly) {
  bool in = false;
  for (std::size_t k = 0; k < poly.size(); ++k) {
    const P& a = poly[k];
    const P& b = poly[(k + 1) % poly.size()];
    if ((a[1] > p[1]) == (b[1] > p[1])) continue;
    const int o = orientation(a, b, p);
    if (o == 0) return std::nullopt;
    // Upward edge with p on its left, or downward edge with p on its right: the ray to +x crosses it.
    if ((b[1] > a[1]) == (o > 0)) in = !in;
  }
  return in;
}

}  // namespace

void check_regions(const Whole& w, std::vector<ItemResult>& out) {
  std::vector<Piece> pieces;
  for (const workspace::Arc& a : w.rep.arcs)
    for (std::size_t k = 0; k + 1 < a.vertices.size(); ++k)
      pieces.push_back({a.id, int(k), {a.vertices[k].x, a.vertices[k].y}, {a.vertices[k + 1].x, a.vertices[k + 1].y},
                        w.piece_bound(a.id, int(k))});
  const PieceGrid grid(std::move(pieces));
  std::set<int> bounding;  // arcs along which some region's polygon runs
  double largest = 0.0, sum = 0.0;
  for (const workspace::Region& r : w.rep.regions) {
    ItemResult it;
    it.kind = ItemKind::region;
    it.index = r.id;
    std::string why;
    const std::set<int> listed(r.arcs.begin(), r.arcs.end());
    std::vector<const std::vector<std::array<double, 2>>*> loops{&r.polygon};
    for (const auto& h : r.holes) loops.push_back(&h);
    Interval area(0.0);
    for (std::size_t l = 0; l < loops.size() && why.empty(); ++l) {
      const auto& poly = *loops[l];
      if (poly.size() < 3) {
        why = (l == 0 ? std::string("its polygon") : "hole " + std::to_string(l - 1)) + " has fewer than 3 vertices";
        break;
      }
      const Interval s = shoelace(poly);
      if (l == 0 ? !(s.lo() > 0.0) : !(s.hi() < 0.0)) {
        why = l == 0 ? "its polygon is not counter-clockwise" : "hole " + std::to_string(l - 1) + " is not clockwise";
        break;
      }
      area = area + s;
      for (std::size_t k = 0; k < poly.size(); ++k) {
        const P p = poly[k], q = poly[(k + 1) % poly.size()];
        bool on = false, on_listed = false, on_uncertified = false;
        grid.near(p, [&](const Piece& c) {
          if (c.h < 0.0) {
            on_uncertified = on_uncertified || distance_to_segment(p, c.a, c.b) <= kSnap;
            return;
          }
          if (!in_capsule(c, p) || !in_capsule(c, q)) return;
          on = true;
          on_listed = on_listed || listed.count(c.arc);
          bounding.insert(c.arc);
        });
        if (!on) {
          why = "edge " + std::to_string(k) + (l == 0 ? "" : " of hole " + std::to_string(l - 1)) + " from " +
                point_text(p) + " to " + point_text(q) +
                (on_uncertified ? " runs along a piece that is not certified" : " runs along no certified piece of an arc");
          break;
        }
        if (!on_listed) {
          why = "edge " + std::to_string(k) + " from " + point_text(p) + " runs along an arc the region does not list";
          break;
        }
      }
    }
    if (why.empty()) why = simple_loops(loops);
    for (std::size_t l = 1; l < loops.size() && why.empty(); ++l) {
      const auto in_outer = inside(loops[l]->front(), r.polygon);
      if (!in_outer || !*in_outer) why = "hole " + std::to_string(l - 1) + " is not proven inside the polygon";
      for (std::size_t m = 1; m < loops.size() && why.empty(); ++m) {
        if (m == l) continue;
        const auto in_other = inside(loops[l]->front(), *loops[m]);
        if (!in_other || *in_other) why = "hole " + std::to_string(l - 1) + " is not proven outside hole " + std::to_string(m - 1);
      }
    }
    if (why.empty()) {
      // The tracer sums its faces' areas; the polygon's shoelace area must agree to rounding.
      const double slack = 1e-9 * std::max(1.0, mag(area));
      if (!(r.area >= area.lo() - slack && r.area <= area.hi() + slack)) {
        char b[160];
        std::snprintf(b, sizeof b, "area: the report says %.12g m^2, its polygon (minus holes) has [%.12g, %.12g] m^2", r.area,
                      area.lo(), area.hi());
        why = b;
      }
      for (int id : r.arcs)
        if (why.empty() && !w.arc_by_id(id)) why = "it lists arc " + std::to_string(id) + ", which the report does not have";
    }
    largest = std::max(largest, r.area);
    sum += r.area;
    if (!r.polygon.empty()) {
      it.x = r.polygon.front()[0];
      it.y = r.polygon.front()[1];
    }
    it.certified = why.empty();
    if (it.certified) {
      char b[96];
      std::snprintf(b, sizeof b, "area %.9g m^2, polygon on certified arc pieces", r.area);
      it.note = b;
    } else {
      it.reason = "region: region " + std::to_string(r.id) + ": " + why;
    }
    out.push_back(std::move(it));
  }
  // The whole: every border arc bounds a region (on one side of it every constraint holds, so a
  // region of its sheet lies along it), and the union's area lies between the largest region's and
  // the sum of all of them.
  ItemResult all;
  all.kind = ItemKind::regions;
  std::string why;
  // Traced without regions (--no-regions): no region, no area, nothing claimed about them.
  const bool none_claimed = w.rep.regions.empty() && w.rep.union_area == 0.0;
  if (w.rep.regions.empty() && !w.rep.arcs.empty() && !none_claimed)
    why = "the report has arcs but no region, and a union_area of " + std::to_string(w.rep.union_area) + " m^2";
  for (const workspace::Arc& a : w.rep.arcs) {
    if (none_claimed) break;
    if (!why.empty()) break;
    const bool border =
        w.rep.cables == 6 ? a.kind != workspace::ConstraintKind::singular : a.border == workspace::BorderRole::outer;
    if (border && !bounding.count(a.id)) why = "arc " + std::to_string(a.id) + " bounds no region";
  }
  const double slack = 1e-9 * std::max(1.0, sum);
  if (why.empty() && !(w.rep.union_area >= largest - slack && w.rep.union_area <= sum + slack)) {
    char b[160];
    std::snprintf(b, sizeof b, "union_area %.9g m^2 is not between the largest region's %.9g and the sum %.9g",
                  w.rep.union_area, largest, sum);
    why = b;
  }
  all.certified = why.empty();
  if (!all.certified) all.reason = "regions: " + why;
  else if (none_claimed) all.note = "no regions: the report claims no area";
  out.push_back(std::move(all));
}

}  // namespace catena::verify::detail
