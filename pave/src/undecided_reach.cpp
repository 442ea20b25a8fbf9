// The reach of a paving's undecided cells from the arcs (undecided_reach.hpp).
#include "catena/pave/undecided_reach.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "catena/workspace/geometry.hpp"

namespace catena::pave {

UndecidedReach undecided_reach(const workspace::Paving& paving, const std::vector<workspace::Arc>& arcs,
                               double within) {
  using workspace::P2;
  std::vector<std::array<P2, 2>> segments;
  for (const workspace::Arc& a : arcs)
    for (std::size_t k = 0; k < a.vertices.size(); ++k) {
      const auto& p = a.vertices[k];
      const auto& q = a.vertices[std::min(k + 1, a.vertices.size() - 1)];
      segments.push_back({P2{p.x, p.y}, P2{q.x, q.y}});
    }
  UndecidedReach r;
  for (const workspace::Cell& c : paving.cells) {
    if (c.kind != workspace::CellKind::undecided) continue;
    const P2 centre{0.5 * (c.x0 + c.x1), 0.5 * (c.y0 + c.y1)};
    double d = std::numeric_limits<double>::infinity();
    for (const auto& s : segments) d = std::min(d, workspace::distance_to_segment(centre, s[0], s[1]));
    d += 0.5 * std::hypot(c.x1 - c.x0, c.y1 - c.y0);
    r.reach = std::max(r.reach, d);
    if (d > within) r.area_beyond += c.area();
  }
  return r;
}

}  // namespace catena::pave
