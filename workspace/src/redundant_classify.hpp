// Private: classification of the arcs of a slice for n > 6 cables, and its regions.
//
// The faces of the arrangement of all arcs are classified by the tension margin at an interior
// point (inside when margin <= T); an arc edge between a face inside and one outside (or the
// unbounded face) is on the outer border, an edge with both sides inside is interior (an arc of one
// triplet that another IK solution crosses). The regions are the faces inside.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "catena/report/report.hpp"

namespace catena::workspace::detail {

struct ArcRole {
  double outer = 0.0, interior = 0.0, outside = 0.0;  // length of the arc's edges of each kind [m]
  BorderRole role() const;  // outer | interior | mixed | outside | none
};

struct ClassifyInput {
  // The margin at a pose (min over the IK variety of the largest tension [N]); +inf when there
  // is no IK solution, NaN when it could not be computed.
  std::function<double(double x, double y)> margin;
  // Optional: true when an IK solution with every tension below T was found at (x, y), which
  // proves margin <= T there (the margin is the least largest tension over the IK variety); the
  // margin is then not computed. False decides nothing.
  std::function<bool(double x, double y)> inside_witness;
  double T = 0.0;
};

struct ClassifyOutput {
  std::vector<ArcRole> arcs;  // per report arc
  long faces = 0, faces_inside = 0, faces_undecided = 0, faces_without_point = 0;
  long faces_by_witness = 0;  // inside from inside_witness, without a margin evaluation
};

// Fills rep.regions and rep.union_area, returns the roles of the arcs.
ClassifyOutput classify_arcs(const ClassifyInput& in, Report& rep);

}  // namespace catena::workspace::detail
