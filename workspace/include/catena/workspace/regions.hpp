// The regions of a slice: the bounded faces of the arrangement of all traced curves, each
// classified by the IK solutions that exist inside it with every constraint within its bound.
// Faces whose solutions continue into each other across a shared edge form one region (one sheet
// of the IK solution set over the plane, as the paper's Fig. 5 separates the branches of S4 and S5).
// Singular curves are edges like the arcs: the two sheets that meet at a fold both end there, so a
// region next to the fold has the singular curve on its border (Region::arcs lists the arcs and
// curves its outer boundary runs along).
#pragma once

#include <functional>
#include <vector>

#include "catena/report/report.hpp"
#include "catena/workspace/geometry.hpp"

namespace catena::workspace {

struct RegionInput {
  std::vector<Polyline> curves;
  std::vector<std::vector<std::vector<double>>> q;  // IK unknowns at every vertex of every curve
  std::vector<int> curve_arc;                       // the report's arc id of each curve
  std::vector<bool> singular;                       // is curve c a singular curve (q holds q and v)?
  // Is q at (x, y) inside (every constraint within its bound, Fx > 0)?
  std::function<bool(double x, double y, const std::vector<double>& q)> feasible;
  // Continue the IK solution q0 at (x0, y0) to (x1, y1); false when it is lost.
  std::function<bool(double x0, double y0, const std::vector<double>& q0, double x1, double y1,
                     std::vector<double>& q1)>
      ik_from;
  // Starting points on the sheets that meet at a fold point (q, v): IK from one vertex of a
  // singular curve is ill-posed, so its faces are reached from these instead.
  std::function<std::vector<std::vector<double>>(const std::vector<double>& qv)> fold_seeds;
  // The sign of det J_q of solution q at (x, y): it tells apart the two sheets that meet at a fold.
  // Optional; used when the straight continuation path between two faces leaves the sheet.
  std::function<int(double x, double y, const std::vector<double>& q)> sheet_sign;
  int threads = 1;
  double snap = 1e-7;
};

struct RegionOutput {
  std::vector<Region> regions;
  double union_area = 0.0;
  long faces = 0;
  // Faces that no IK continuation from their border reached (Newton lost, or the path left the
  // sheet): neither inside nor outside. They are in no region, and the caller says so.
  long unreached = 0;
  double unreached_area = 0.0;
};

RegionOutput build_regions(const RegionInput& in);

}  // namespace catena::workspace
