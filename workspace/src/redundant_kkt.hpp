// Private: the stationary pieces of the border for n > 6 cables (issue 7).
//
// An arc of n - 5 cables at T is on the border only where the KKT multipliers of the min-max
// problem of its cables are all positive. Where one of them, lambda_j, goes through 0 (a split
// point, refined on KktEvent: the (n - 5)-cable family plus lambda_j = 0, x and y free) the border
// continues as a piece with the other n - 6 cables at T, a stationary point of the min-max with
// fewer active cables (robots/kkt_systems.hpp, KktFamily<n, k>), on the side where cable j is
// below T. Each piece is followed by a predictor along the family's tangent and Newton on the
// square system with the coordinate of larger tangent component fixed (KktFixed), until
//   - one of its multipliers reaches 0: "multiplier"; the piece with k - 1 cables starts there
//     (on the side where the dropped cable is below T), for k - 1 >= 1;
//   - an inactive tension cable reaches T: "cable j at T"; with k + 1 = n - 5 this is a point of
//     an arc with lambda_j = 0, linked to a split point of a traced arc when one is there; else
//     the piece with k + 1 cables starts there (on the side where lambda_j > 0);
//   - the second-order condition fails (the reduced Hessian of the Lagrangian on the tangent of
//     the active set within the variety, checked in floating point only): "singular";
//   - closure, another constraint's bound, Newton failing below step_min, or the step limits.
// Each vertex is certified by Krawczyk (solvers/, outward-rounded Interval) on KktFixed over a
// small box around the Newton point: a unique zero of the piece's equations (with its
// multipliers) in that box; an event vertex (where the piece starts, where it stops at a
// multiplier or at a bound) on its KktEvent instead, x and y free: the unique point of the piece
// in its box where the multiplier vanishes or the constraint reaches its bound. A vertex not
// proven so is written certified = false. Nothing is proven between vertices here (verify/ does
// that). When Newton from the linear guess does not reach an event, the step towards it is cut
// (by 4, down to step_min) before the piece is given up as "lost".
// Vertex q = (q[3n], mu[2n + 6], lam[k - 1]); the arc's `leading` has the k cables.
// Only tension constraints take part; the ideal-cable model is left alone (its border is made of
// LP vertices with n - 5 cables at a bound).
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "catena/report/report.hpp"
#include "catena/robots/model.hpp"
#include "catena/workspace/tracer.hpp"
#include "trace_setup.hpp"

namespace catena::workspace::detail {

struct StationaryInput {
  const CdprModel* model = nullptr;
  const std::vector<Constraint>* cons = nullptr;  // the tracer's; tension constraints are 0..n-1
  const TraceOptions* opt = nullptr;
  std::function<void(const std::string& stage, const std::string& message)> say;
};

// Appends the pieces to rep.arcs (ids continue the numbering), their sorted constraint indices to
// `leading` and their per-vertex signs to `kkt` (1: every lambda > 0 and the second-order test
// passes, -1: not), and fills rep.counts["stationary_*"] and notes.
template <int n>
void trace_stationary_pieces(const StationaryInput& in, Report& rep, std::map<int, std::vector<int>>& leading,
                             std::vector<std::vector<int>>& kkt);

}  // namespace catena::workspace::detail
