// The reach of a paving's undecided cells from the arcs (undecided_reach.hpp).
#include "catena/pave/undecided_reach.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace catena::pave {

namespace {

struct Segment {
  double ax, ay, bx, by;
};

double distance(const Segment& s, double x, double y) {
  const double ux = s.bx - s.ax, uy = s.by - s.ay;
  const double len2 = ux * ux + uy * uy;
  double t = len2 > 0.0 ? ((x - s.ax) * ux + (y - s.ay) * uy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(x - (s.ax + t * ux), y - (s.ay + t * uy));
}

}  // namespace

UndecidedReach undecided_reach(const workspace::Paving& paving, const std::vector<workspace::Arc>& arcs,
                               double within) {
  std::vector<Segment> segments;
  for (const workspace::Arc& a : arcs)
    for (std::size_t k = 0; k < a.vertices.size(); ++k) {
      const auto& p = a.vertices[k];
      const auto& q = a.vertices[std::min(k + 1, a.vertices.size() - 1)];
      segments.push_back({p.x, p.y, q.x, q.y});
    }
  UndecidedReach r;
  for (const workspace::Cell& c : paving.cells) {
    if (c.kind != workspace::CellKind::undecided) continue;
    const double cx = 0.5 * (c.x0 + c.x1), cy = 0.5 * (c.y0 + c.y1);
    double d = std::numeric_limits<double>::infinity();
    for (const Segment& s : segments) d = std::min(d, distance(s, cx, cy));
    d += 0.5 * std::hypot(c.x1 - c.x0, c.y1 - c.y0);
    r.reach = std::max(r.reach, d);
    if (d > within) r.area_beyond += c.area();
  }
  return r;
}

}  // namespace catena::pave
