// The workspace tracer for suspended robots with more than 6 cables (paper section IV), n = 8.
// At a pose the IK is an (n - 6)-dimensional variety; a border point has n - 5 leading cables
// (three for COGIRO) at H_j = T^2, and the square system of an arc is BorderSystem<n, n - 5>
// (25 x 25 for n = 8).
//
//   extremal poses (IV-B): from the min-max IK solution at the start, moves along x+, x-, y+, y-.
//     A move keeps the IK square by fixing the unstrained lengths of n - 6 cables at their current
//     values (every pair for n = 8) and takes the largest Kantorovich-certified step among them
//     that keeps every H_j <= T^2. When a cable reaches T^2 it stays there (it becomes active and
//     one fixed length less is needed); with n - 6 active cables the move is one system, and the
//     next cable to reach T^2 gives a border point (the 25 x 25 system with the moving coordinate
//     free). This is the paper's "stop when three H_j come close to T^2", solved exactly.
//   continuation: each arc of a triplet is followed with certified steps until a fourth cable
//     reaches T^2 (an end-point, BorderSystem<n, n - 4> with x and y free), closure or a singularity;
//   completion: at an end-point with four cables at T^2 the other three triplets start arcs,
//     each on the side where its fourth cable is below T^2;
//   classification: the faces of the arrangement of all arcs are classified by the tension margin
//     (min over the IK variety of the largest tension, Ipopt) at an interior point; an arc is on
//     the outer border where it separates a face inside from one outside, interior where both
//     sides are inside (the paper's "interior criss-crossed by arcs"). The KKT multipliers of the
//     min-max problem give the local, certified check (all of one sign on the outer border).
//   regions: the faces inside; union_area is their total area.
// The ideal-cable model goes through the same tracer (cables straight; a cable may also go
// slack, a lower bound of 1 N as in the 6-cable tracer).
#pragma once

#include "catena/report/report.hpp"
#include "catena/robots/robot.hpp"
#include "catena/workspace/tracer.hpp"

namespace catena::workspace {

// Robots that this tracer handles (n > 6) rather than trace() (n = 6).
inline bool is_redundant(const Robot& robot) { return robot.n() > 6; }

// Throws std::invalid_argument (one line) when the start pose is not in the workspace or the
// cable count is not supported.
Report trace_redundant(const Robot& robot, const TraceOptions& opt);

}  // namespace catena::workspace
