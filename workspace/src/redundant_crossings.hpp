// Private: the crossings of border arcs for n > 6 cables (paper IV-C: "an interior criss-crossed by
// arcs", Fig. 8). An arc of triplet {j1, j2, j3} is the border of the sheet of IK solutions where
// those three cables reach T; where it crosses the arc of another triplet, the pose M carries two
// different IK solutions, one on each arc. M is a zero of the square system
//
//   ArcCrossingSystem<n>  u = (qa, qb, x, y), 6n + 2 unknowns (50 for n = 8);
//                         f = (IK(qa, x, y), the n - 5 leading constraints of arc a on qa,
//                              IK(qb, x, y), the n - 5 leading constraints of arc b on qb),
//                         the same rows in the same order as verify/'s CrossingSystemN<n>,
//                         written from the model's ik_residuals and limit_residual.
//
// list_redundant_crossings: every intersection of two arc polylines (or of an arc with itself,
// away from its shared vertices) is refined by Newton on this system and certified by the
// Kantorovich test (rows balanced as the tracer's vertices are); the result is appended to
// rep.crossings. Intersections where both arcs carry the same IK solution (shared end-points, the
// vertex where an arc was split, a point where two triplets share a border point) are not
// crossings of different solutions and are not listed. Intersections whose refinement finds no
// crossing on both arcs are undecided: not listed as crossings (there is no solution to prove),
// but named in the notes and counted (counts["crossing_hits_undecided"]). On COGIRO they are
// the chords of near-parallel arcs a fraction of a millimetre apart.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "catena/interval/interval.hpp"
#include "catena/report/report.hpp"
#include "catena/robots/hessian_bound.hpp"
#include "catena/robots/model.hpp"
#include "trace_setup.hpp"

namespace catena::workspace::detail {

template <int n>
struct ArcCrossingSystem {
  static constexpr int K = n - 5;            // leading constraints of an arc
  static constexpr int Q = 3 * n;            // IK unknowns of one solution
  static constexpr int S = 2 * n + 6 + K;    // rows per solution
  static constexpr int N = 2 * Q + 2;
  static constexpr int M = 2 * S;
  static_assert(M == N, "ArcCrossingSystem: square for every n");
  static constexpr int X = 2 * Q, Y = 2 * Q + 1;

  const CdprModel* model = nullptr;
  std::array<Limit, K> limits_a{}, limits_b{};
  double z = 0.0;

  template <class T>
  void operator()(const std::array<T, N>& u, std::array<T, M>& f) const {
    model->ik_residuals(u.data(), u[X], u[Y], T(z), f.data());
    for (int j = 0; j < K; ++j) f[2 * n + 6 + j] = model->limit_residual(limits_a[j], u.data());
    model->ik_residuals(u.data() + Q, u[X], u[Y], T(z), f.data() + S);
    for (int j = 0; j < K; ++j) f[S + 2 * n + 6 + j] = model->limit_residual(limits_b[j], u.data() + Q);
  }

  // out_r >= sum_jk d_j d_k |d2 f_r / du_j du_k| over X (robots/hessian_bound.hpp): per cable of
  // each solution, with x and y free and z a constant.
  void hessian_row_bounds(const std::array<Interval, N>& U, const std::array<double, N>& d,
                          std::array<double, M>& out) const {
    for (int s = 0; s < 2; ++s) {
      const int o = s * Q;
      ik_hessian_rows(*model, [&](int i) {
        return cable_hessian_rows(*model, i, {U[o + 3 * i], U[o + 3 * i + 1], U[o + 3 * i + 2], U[X], U[Y], Interval(z)},
                                  {d[o + 3 * i], d[o + 3 * i + 1], d[o + 3 * i + 2], d[X], d[Y], 0.0});
      }, out.data() + s * S);
      const std::array<Limit, K>& lim = s == 0 ? limits_a : limits_b;
      for (int j = 0; j < K; ++j) {
        const int c = lim[j].cable;
        out[s * S + 2 * n + 6 + j] = limit_hessian_row(*model, lim[j], {U[o + 3 * c], U[o + 3 * c + 1], U[o + 3 * c + 2]},
                                                       {d[o + 3 * c], d[o + 3 * c + 1], d[o + 3 * c + 2]});
      }
    }
  }
};

struct RedundantCrossingOptions {
  double z = 0.0;          // the slice's altitude
  bool certify = true;     // run the Kantorovich test on each refined crossing
  // A refined crossing belongs to an arc when its pose is within this distance of the arc's
  // polyline [m] (the chords of a 0.25 m step are a few millimetres off the true curve).
  double on_arc = 0.02;
  std::function<void(const std::string& stage, const std::string& message)> progress;
};

// What the listing met, per polyline intersection examined.
struct RedundantCrossingStats {
  long hits = 0;            // intersections of two polylines (or of one with itself)
  long same_solution = 0;   // both arcs with the same IK solution there: not a crossing
  long joined = 0;          // ... of which Newton joined the two solutions (named in the notes)
  long listed = 0;          // appended to rep.crossings
  long solved = 0, certified = 0;
  long unsolved = 0;        // no crossing on both arcs found: undecided, in the notes
  long duplicates = 0;      // refined to a crossing already listed
  long off_arcs = 0;        // refined to a zero of the system that is not on both arcs' traced parts
  long skipped_arcs = 0;    // arcs with < 2 vertices or without n - 5 constraints of the slice
  long tests = 0;           // Kantorovich tests
  double seconds = 0.0;
};

// Lists the crossings of the arcs of `rep` (8 cables), appends them to
// rep.crossings (ids continue rep.crossings), sets rep.counts["crossings"],
// counts["crossings_certified"], counts["crossing_hits"], counts["crossing_hits_undecided"],
// timings["crossings"] and adds notes (the figures; the undecided intersections by name).
// `cons` are the slice's constraints (border_constraints): an arc's `leading` names them.
// Throws std::invalid_argument for another cable count.
RedundantCrossingStats list_redundant_crossings(const CdprModel& model, const std::vector<Constraint>& cons,
                                                const RedundantCrossingOptions& opt, Report& rep);

}  // namespace catena::workspace::detail
