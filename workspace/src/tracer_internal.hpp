// The 6-cable tracer (paper section III), shared by its stage files trace_*.cpp and tracer.cpp:
// the systems and helpers of the stages and the Tracer class that holds the report being built.
// Internal to workspace/.
#pragma once

#include "catena/workspace/tracer.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "catena/robots/crossing_system.hpp"
#include "catena/robots/ik_enumeration.hpp"
#include "catena/robots/systems.hpp"
#include "catena/solvers/kantorovich.hpp"
#include "catena/workspace/geometry.hpp"
#include "catena/workspace/regions.hpp"
#include "catena/workspace/step.hpp"
#include "follow.hpp"
#include "trace_setup.hpp"
#include "tracer_base.hpp"

namespace catena::workspace::tracer6 {

constexpr int n = 6;
constexpr int Q = 3 * n;
using Qv = std::array<double, Q>;

using Clock = std::chrono::steady_clock;
inline double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Where a singular curve leaves the workspace (robots/systems.hpp): there the arc of the stopping
// constraint touches the fold, and the two curves share this point as a vertex of the regions.
using FoldEnd6 = FoldEndSystem<n>;

using detail::Constraint;
using detail::make_vertex;
using detail::residual_of;

inline std::vector<double> q_floor(int extra) { return detail::q_floor(n, extra); }

// The distance of two IK solutions (follow.hpp), over the first Q unknowns.
inline double q_distance(const std::vector<double>& a, const std::vector<double>& b) {
  return detail::q_distance(a, b, Q);
}

// An arc (one leading constraint, one free coordinate) or a singular curve as a family of square
// systems in z = (unknowns..., free coordinate), parametrised by the fixed coordinate (follow.hpp).
using ArcFamily = detail::ArcFamily<n, 1>;

struct SingularFamily {
  static constexpr int N = 2 * Q + 1;
  static constexpr bool has_end_points = false;  // where a constraint stops it, the curve ends
  using Sys = SingularSystem<n>;
  const CdprModel* model;
  double zc;
  Sys make(int axis, double fixed, const std::array<double, N>& z) const {
    Eigen::Vector3d C(0.0, 0.0, zc);
    C[1 - axis] = fixed;
    // c = v / |v|^2 at the current point, so that c . v = 1 there.
    std::array<double, Q> c;
    double s = 0.0;
    for (int k = 0; k < Q; ++k) s += z[Q + k] * z[Q + k];
    for (int k = 0; k < Q; ++k) c[k] = z[Q + k] / s;
    return Sys(*model, C, axis, c);
  }
  std::vector<double> floor() const {
    std::vector<double> f = q_floor(0);
    for (int k = 0; k < Q; ++k) f.push_back(1e-3);
    f.push_back(1.0);
    return f;
  }
};

class Tracer : detail::TracerBase<n, Tracer> {
  friend class detail::TracerBase<n, Tracer>;

 public:
  Tracer(const Robot& robot, const TraceOptions& opt) : TracerBase(robot, opt) {
    if (model_.n() != n) throw std::invalid_argument("the tracer handles robots with 6 cables; " + robot.name + " has " + std::to_string(model_.n()));
  }

  Report run();

 private:
  struct Seed {  // a singular point to start a singular curve from
    int branch;
    double x, y;
    Qv q;
    int axis;  // the axis of the motion that met it
    std::string source;
    double sign;  // +-1: that motion was along the IK at fixed other coordinate; 0: along an arc
  };

  // "" when q is inside the slice's workspace (every constraint within its bound up to rounding,
  // Fx > 0); else the first condition it violates.
  std::string outside(const double* q) const {
    for (int i = 0; i < n; ++i)
      if (!(q[3 * i] > 0.0)) return "Fx_" + std::to_string(i + 1) + " <= 0";
    for (int c = 0; c < int(cons_.size()); ++c) {
      const Limit& l = cons_[c].lim;
      const double scale = l.kind == LimitKind::tension_a || l.kind == LimitKind::tension_b ? l.value * l.value
                                                                                          : std::max(1.0, std::fabs(l.value));
      if (violation(c, q) > 1e-9 * scale)
        return to_string(cons_[c].lead.kind) + " " + std::to_string(cons_[c].lead.cable) + " beyond its bound";
    }
    return "";
  }
  std::vector<std::array<double, Q>> start_solutions();
  void extremal_search(int branch, const Qv& q0, int axis, double sign, std::vector<Extremal>& out,
                       std::vector<Seed>& seeds);
  void trace_arc_from(int branch, const std::vector<int>& lead, const std::array<double, Q + 1>& z, int axis,
                      double fixed, const std::string& start, bool both_ways, P2 dir, int from_end_point);
  // The leading constraint of an arc (-1: a singular curve).
  int arc_constraint(int arc) const {
    const std::vector<int>& l = arc_leading_.at(arc);
    return l.empty() ? -1 : l[0];
  }
  void crossings(std::vector<Seed>& seeds);
  void probe(Crossing& cr, int side, const Qv& q0, std::vector<Seed>& seeds);
  void singular_curves(std::vector<Seed>& seeds);
  void refine_towards_fold(Seed& s) const;
  void solve_fold_ends();
  void normalise_kernels();
  void record_fold_ends();
  void regions();

  std::vector<Seed> seeds_;
  // The ends of singular curves solved on FoldEndSystem: the arc of `constraint` touches the fold there.
  struct FoldEnd {
    int arc;
    bool back;  // the last vertex (else the first)
    int constraint;
    double x, y;
    std::vector<double> q;  // q and v
  };
  std::vector<FoldEnd> fold_ends_;
  const FoldEnd* fold_end_at(int arc, std::size_t k) const;  // the fold end that vertex k of arc is
};

}  // namespace catena::workspace::tracer6
