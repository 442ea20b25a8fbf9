// The proofs of a paving's cells (report/paving.hpp), from the certificate each cell carries.
// `catena pave` decides a cell with them and `catena verify` runs them again on what the paving
// file states: nothing of the search that produced a certificate is trusted.
//
//   prove_inside   the IK over the cell (robots' IkSliceFamily<n, n - 6>, the cell's x, y as
//                  parameters) has, for every pose of the cell, exactly one zero around the chord
//                  (solvers/parametric_krawczyk.hpp), and over the enclosure of those zeros
//                  Fx_i > 0, 0 < L0_i < the length bound and every slice constraint holds
//                  strictly. For 6 cables the sign of det J_q over the cell is proven and must be
//                  the certificate's `sheet`.
//   admissible_over  the second half of prove_inside: over an enclosure q (3n intervals, model.hpp's
//                  layout) of the zeros, Fx_i > 0, 0 < L0_i < the length bound and every slice
//                  constraint hold strictly. pave runs it on the enclosure its own Krawczyk test
//                  proved, so that an inside cell costs one test, not two.
//   prove_outside  equilibrium: robots/force_bound.hpp's bound for the certificate's direction
//                  is negative over the cell; length: the cable cannot reach from any pose of it.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "catena/interval/interval.hpp"
#include "catena/report/paving.hpp"
#include "catena/report/slice_constraints.hpp"
#include "catena/robots/model.hpp"

namespace catena::verify {

using workspace::length_bound;

// The sub-boxes per axis over which the chord's residual is enclosed (parametric_krawczyk's splits).
inline constexpr int kResidualSplits = 4;

// The point p0 of a cell's chord.
inline std::array<double, 2> cell_centre(const workspace::Cell& c) {
  return {0.5 * c.x0 + 0.5 * c.x1, 0.5 * c.y0 + 0.5 * c.y1};
}

struct CellProof {
  bool proven = false;
  std::string reason;  // when not proven: which test failed
};

CellProof prove_inside(const CdprModel& model, const workspace::Slice& slice,
                       const std::vector<workspace::SliceConstraint>& constraints, const workspace::Cell& cell);
CellProof admissible_over(const CdprModel& model, const workspace::Slice& slice,
                          const std::vector<workspace::SliceConstraint>& constraints, const Interval* q);
CellProof prove_outside(const CdprModel& model, const workspace::Slice& slice, const workspace::Cell& cell);

}  // namespace catena::verify
