// The claims of a report as a whole, checked once its items are proven (verify_whole in
// catena/verify/certificate.hpp). Each check is a source of its own:
//   whole_topology.cpp   the border is closed: every arc end is an end-point, a closure, a fold
//                        end or a link to the next piece; end-points join the arcs they name; the
//                        vertices of each arc are in order along its curve;
//   whole_regions.cpp    every region's polygon is a chain of certified arc pieces, its area is
//                        the polygon's, every border arc bounds a region;
//   whole_branches.cpp   the branches are those of the start pose's certified IK enumeration.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "catena/verify/certificate.hpp"

namespace catena::verify::detail {

struct Whole {
  const workspace::Report& rep;
  const Robot& robot;
  const CdprModel& model;
  const VerifyOptions& opt;
  // The items' results, by (kind, arc id, index).
  std::map<std::pair<int, int>, const ItemResult*> piece, vertex;
  std::map<int, const ItemResult*> arc;

  Whole(const workspace::Report& r, const Robot& rb, const CdprModel& m, const VerifyOptions& o,
        const std::vector<ItemResult>& items);
  // The certified bound of piece k of arc `id`, or -1 when that piece is not certified.
  double piece_bound(int id, int k) const;
  const workspace::Arc* arc_by_id(int id) const;
  // (x, y) is a vertex of arc a, or lies on the true curve of one of its certified pieces as far as
  // the piece's bound tells: within h + kSnap of its segment.
  bool on_arc(const workspace::Arc& a, double x, double y) const;
  const workspace::EndPoint* end_point_by_id(int id) const;
};

// The tracer's polygons merge points closer than 1e-7 m (workspace/geometry.hpp arrangement_faces);
// a point counts as on a piece within this much more than the piece's Hausdorff bound.
inline constexpr double kSnap = 2e-7;  // [m]

// An upper bound on the distance from p to the segment [a, b], proven in interval arithmetic.
double distance_to_segment(double px, double py, double ax, double ay, double bx, double by);

// Two reported points are the same point (an arc's end vertex at its end-point): 1e-9 relative.
bool same_point(double x0, double y0, double x1, double y1);

void check_topology(const Whole& w, std::vector<ItemResult>& out);
void check_regions(const Whole& w, std::vector<ItemResult>& out);
void check_branches(const Whole& w, std::vector<ItemResult>& out);

}  // namespace catena::verify::detail
