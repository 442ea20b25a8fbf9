// Plane geometry of the traced border: tangents, closure of a loop, crossings of polylines, and
// the faces of the arrangement of all arcs (the candidate pieces of the regions).
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

namespace catena::workspace {

using P2 = std::array<double, 2>;
using Polyline = std::vector<P2>;

// Unit tangent from the last two points of a polyline (oriented from a to b).
P2 unit_tangent(const P2& a, const P2& b);

// Signed area (positive when counter-clockwise), shoelace formula.
double signed_area(const Polyline& polygon);

// Is p inside the closed polygon (even-odd rule)?
bool point_in_polygon(const Polyline& polygon, const P2& p);

// Where the segments [a, b] and [c, d] cross: a + t (b - a) = c + u (d - c), t, u in [0, 1].
struct SegmentHit {
  double t = 0.0, u = 0.0;
  P2 p{};
};
std::optional<SegmentHit> segment_crossing(const P2& a, const P2& b, const P2& c, const P2& d);

// All crossings of two polylines: segment i of a with segment j of b.
struct PolylineHit {
  std::size_t i = 0, j = 0;
  double t = 0.0, u = 0.0;
  P2 p{};
};
std::vector<PolylineHit> polyline_crossings(const Polyline& a, const Polyline& b);

// Closure of a continuation: does the new segment [prev, p] pass within tol of the first vertex
// (having left it by more than 4 tol since)?
bool closes_loop(const Polyline& path, const P2& p, double tol);

// Distance from p to the segment [a, b].
double distance_to_segment(const P2& p, const P2& a, const P2& b);

// The bounded faces of the planar arrangement of a set of polylines. Crossings split the segments;
// vertices closer than `snap` are merged. Each face is a counter-clockwise polygon, with the
// inner boundaries of arrangement components inside it as holes, and the indices of the polylines
// that bound it.
struct Face {
  Polyline polygon;
  std::vector<Polyline> holes;
  double area = 0.0;  // polygon minus holes
  std::vector<int> curves;  // polylines contributing edges to the outer boundary
  // For each boundary edge (polygon[k], polygon[k+1]): the polyline it belongs to.
  std::vector<int> edge_curve;
};
std::vector<Face> arrangement_faces(const std::vector<Polyline>& curves, double snap);

// A point strictly inside a face (not in its holes), at distance about `depth` from its border.
std::optional<P2> interior_point(const Face& f);

}  // namespace catena::workspace
