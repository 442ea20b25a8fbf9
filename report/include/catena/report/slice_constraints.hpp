// The constraints that bound a slice of the workspace, read from the report's Slice, in the order
// the tracer indexes them and the report names them ({"kind", "cable"}):
//   tension   T_j <= T: H_j at B (the paper's) or the exact tension at A (slice.tension);
//   slack     ideal cables only: T_j >= kSlackTension, always at B (an ideal cable's tension is
//             the same along it);
//   length    L0_j <= L_max, when the slice has a length limit;
//   altitude  the lowest point of cable j >= h, when the slice has one.
// The tracer follows them and verify proves against them: both build them here.
#pragma once

#include <vector>

#include "catena/report/report.hpp"
#include "catena/robots/model.hpp"

namespace catena::workspace {

// An ideal cable's IK degenerates as its tension vanishes: its lower bound is a border too.
inline constexpr double kSlackTension = 1.0;  // [N]

// The bound on the unstrained lengths in the workspace's definition when the slice has no length
// limit: the IK enumerations and the paving search L0 up to it.
inline constexpr double kLengthBoundWithoutLimit = 100.0;  // [m]
inline double length_bound(const Slice& s) { return s.L_max > 0.0 ? s.L_max : kLengthBoundWithoutLimit; }

struct SliceConstraint {
  Leading lead;       // the report's name: kind and cable (1-based)
  Limit lim;          // the model's residual (robots/model.hpp)
  double sign = 1.0;  // sign * limit_residual <= 0 inside: +1 for the upper bounds tension and
                      // length, -1 for the lower bounds slack and altitude
};

std::vector<SliceConstraint> slice_constraints(const Slice& slice, int n);

}  // namespace catena::workspace
