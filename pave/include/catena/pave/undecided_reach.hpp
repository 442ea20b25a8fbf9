// How far a paving's undecided cells reach from a trace report's border: what is left to prove
// once the paving is done, measured against the arcs the tracer certified.
//
//   undecided_reach(paving, arcs, within) -> {reach, area_beyond}
//     reach:       an upper bound of the distance from any point of an undecided cell to the
//                  arcs (their vertices joined by segments): per cell, the distance from its centre
//                  plus its half diagonal (triangle inequality). 0 without undecided cells; +inf
//                  with undecided cells and no arc vertex.
//     area_beyond: the area of the undecided cells whose bound exceeds `within` [m^2].
// Floating point: a measure of the proof's thinness, not a certified distance.
#pragma once

#include <vector>

#include "catena/report/paving.hpp"
#include "catena/report/report.hpp"

namespace catena::pave {

struct UndecidedReach {
  double reach = 0.0;        // [m]
  double area_beyond = 0.0;  // [m^2]
};

UndecidedReach undecided_reach(const workspace::Paving& paving, const std::vector<workspace::Arc>& arcs,
                               double within);

}  // namespace catena::pave
