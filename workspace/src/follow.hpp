// Private: the continuation of paper section III-B, for every number of cables. A curve of the
// border (an arc: the IK and K leading constraints at their bound; or a singular curve) is a
// family of square systems in z = (unknowns..., free coordinate), parametrised by the other pose
// coordinate. follow_curve walks it with certified steps until another constraint reaches its
// bound (an end-point, or the end of the curve), the curve closes, or a step fails.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include "balanced_step.hpp"
#include "catena/report/report.hpp"
#include "catena/robots/systems.hpp"
#include "catena/workspace/geometry.hpp"
#include "catena/workspace/step.hpp"
#include "catena/workspace/tracer.hpp"

namespace catena::workspace::detail {

// The floors of the unknowns' scales (unknown_scale): 10 N for the forces, 1 m for the lengths,
// 1 m for each of `extra` pose coordinates.
inline std::vector<double> q_floor(int n, int extra) {
  std::vector<double> f;
  for (int i = 0; i < n; ++i) f.insert(f.end(), {10.0, 10.0, 1.0});  // Fx, Fz [N], L0 [m]
  f.insert(f.end(), extra, 1.0);
  return f;
}

// The relative distance of two IK solutions over their first Q unknowns (fewer if either is
// shorter), with the floors of q_floor (10 N, 1 m): a nearly slack cable (a force near 0) must not
// make two close solutions look far apart.
inline double q_distance(const double* a, const double* b, int Q) {
  double d = 0.0;
  for (int k = 0; k < Q; ++k)
    d = std::max(d, std::fabs(a[k] - b[k]) / std::max({std::fabs(a[k]), std::fabs(b[k]), k % 3 == 2 ? 1.0 : 10.0}));
  return d;
}
inline double q_distance(const std::vector<double>& a, const std::vector<double>& b, int Q) {
  return q_distance(a.data(), b.data(), std::min({Q, int(a.size()), int(b.size())}));
}

// A vertex at (x, y) whose solution is the first nu unknowns of u.
inline Vertex make_vertex(double x, double y, const double* u, int nu, bool certified, double residual) {
  Vertex v;
  v.x = x;
  v.y = y;
  v.q.assign(u, u + nu);
  v.certified = certified;
  v.residual = residual;
  return v;
}

// An arc of K leading constraints (BorderSystem<n, K>: one free coordinate).
template <int n, int K>
struct ArcFamily {
  static constexpr int N = 3 * n + 1;
  static constexpr bool has_end_points = true;  // it ends where another constraint reaches its bound
  using Sys = BorderSystem<n, K>;
  const CdprModel* model;
  std::array<Limit, K> limits;
  double zc;
  Sys make(int axis, double fixed, const std::array<double, N>&) const {
    Eigen::Vector3d C(0.0, 0.0, zc);
    C[1 - axis] = fixed;
    return Sys(*model, limits, C, axis);
  }
  std::vector<double> floor() const { return q_floor(n, 1); }
};

// How the certified step length evolves: continuation_step, doubled after a first test that
// passed (next_step); or balanced_step with the tangent, then the Hermite predictor, and the next
// step from the test's h.
enum class StepRule { doubling, balanced };

// The largest component of r, a non-finite one as infinity.
template <class S, std::size_t N>
double residual_of(const S& sys, const std::array<double, N>& z) {
  double r = 0.0;
  for (double v : evaluate(sys, z)) r = std::max(r, std::isfinite(v) ? std::fabs(v) : INFINITY);
  return r;
}

// The tracer's side of a continuation (a Host):
//   first_violated(z_old, z_new): the first other constraint z_new violates, with the fraction of
//       the step where it reaches its bound (std::optional<std::pair<int, double>>);
//   end_point(c, z, pose): the end-point where constraint c joins the arc near z (its id), or -1;
//   end_vertex(id): that end-point as a vertex;
//   lost(pose, z, axis): no step could be taken from z, moving along axis;
//   admissible(z): the cables pull (Fx > 0 and L0 > 0);
//   same_solution(z, z_first): closure, back on the first vertex's IK solution.
// Returns why it stopped; the vertices after the first go to `out`, the end-point reached to
// `end_point` (-1: none), the Kantorovich tests run are added to `tests`.
template <class Fam, class Host>
Stop follow_curve(const Fam& fam, std::array<double, Fam::N> z, int axis, double p, P2 dir, const TraceOptions& opt,
                  StepRule rule, const StepOptions& sopt, Host& host, std::vector<Vertex>& out, int& end_point,
                  long& tests) {
  constexpr int N = Fam::N;
  using Vec = Eigen::Matrix<double, N, 1>;
  end_point = -1;
  const std::vector<double> floor = fam.floor();
  auto pose = [&](const std::array<double, N>& u, int ax, double fixed) {
    P2 pt;
    pt[ax] = u[N - 1];
    pt[1 - ax] = fixed;
    return pt;
  };
  auto vertex = [](const P2& at, const std::array<double, N>& u, bool certified, double residual) {
    return make_vertex(at[0], at[1], u.data(), N - 1, certified, residual);
  };
  const std::array<double, N> z_first = z;
  Polyline path{pose(z, axis, p)};
  double eps = opt.certified ? opt.step * 0.25 : opt.step;
  bool switched = false;
  // The previous vertex on the same axis: its point and dz/dp, for the second-order predictors.
  Vec dz_prev = Vec::Zero();
  std::array<double, N> z_prev{};
  double p_prev = 0.0;
  int axis_prev = -1;
  for (int it = 0; it < opt.max_vertices; ++it) {
    auto make = [&](double pp) { return fam.make(axis, pp, z); };
    const Vec dz = parameter_derivative(make, p, z);
    const P2 here = pose(z, axis, p);
    if (!dz.allFinite()) {
      host.lost(here, z, axis);
      return {opt.certified ? StopKind::singular : StopKind::lost};
    }
    P2 t;
    t[1 - axis] = 1.0;
    t[axis] = dz(N - 1);
    const double tn = std::hypot(t[0], t[1]);
    t = {t[0] / tn, t[1] / tn};
    const double sgn = t[0] * dir[0] + t[1] * dir[1] < 0.0 ? -1.0 : 1.0;
    if (std::fabs(t[axis]) > std::fabs(t[1 - axis]) && !switched) {
      // Step along the larger tangent component: the other coordinate becomes the free one.
      const double free_value = z[N - 1];
      z[N - 1] = p;
      p = free_value;
      axis = 1 - axis;
      switched = true;
      --it;
      continue;
    }
    switched = false;
    const bool have_prev = axis_prev == axis && p != p_prev;
    double next_eps = opt.step;
    StepResult<N> st;
    if (!opt.certified || rule == StepRule::doubling) {
      // d2z/dp2 from the last two tangents.
      Vec d2;
      if (have_prev) d2 = (dz - dz_prev) / (p - p_prev);
      st = continuation_step(make, p, z, dz, sgn * eps, floor, sopt, have_prev ? &d2 : nullptr);
      next_eps = opt.certified ? next_step(st.eps, st.tests, opt.step) : opt.step;
    } else if (have_prev) {
      st = balanced_step(make, p, z, hermite_predictor(p_prev, z_prev, dz_prev, p, z, dz), 4.0, sgn * eps, floor,
                         sopt, next_eps);
    } else {
      st = balanced_step(make, p, z, tangent_predictor(z, dz), 2.0, sgn * eps, floor, sopt, next_eps);
    }
    dz_prev = dz;
    z_prev = z;
    p_prev = p;
    axis_prev = axis;
    tests += st.tests;
    if (!st.ok) {
      host.lost(here, z, axis);
      return {opt.certified ? StopKind::singular : StopKind::lost};
    }
    const P2 next = pose(st.z, axis, p + st.eps);
    const auto sys_next = fam.make(axis, p + st.eps, z);
    // Another constraint reached its bound: an end-point (arcs) or the end of the curve.
    if (const auto hit = host.first_violated(z.data(), st.z.data())) {
      const auto [c, tt] = *hit;
      std::array<double, N> zi;
      for (int k = 0; k < N; ++k) zi[k] = z[k] + tt * (st.z[k] - z[k]);
      const P2 pi{here[0] + tt * (next[0] - here[0]), here[1] + tt * (next[1] - here[1])};
      if constexpr (Fam::has_end_points) {
        if (const int e = host.end_point(c, zi.data(), pi); e >= 0) {
          out.push_back(host.end_vertex(e));
          end_point = e;
          return {StopKind::end_point};
        }
      }
      out.push_back(vertex(pi, zi, false, residual_of(sys_next, zi)));
      return {StopKind::bound};
    }
    if (!host.admissible(st.z.data())) return {StopKind::bound};
    // Closure: back at the first vertex, on the same IK solution.
    if (closes_loop(path, next, 0.75 * std::max(std::fabs(st.eps), 1e-3)) &&
        host.same_solution(st.z.data(), z_first.data()))
      return {StopKind::closed};  // the caller closes the polyline with the first vertex
    out.push_back(vertex(next, st.z, st.certified, residual_of(sys_next, st.z)));
    path.push_back(next);
    dir = unit_tangent(here, next);
    z = st.z;
    p += st.eps;
    eps = opt.certified ? std::min(next_eps, opt.step) : opt.step;
    if (std::hypot(next[0] - opt.start_x, next[1] - opt.start_y) > opt.range) return {StopKind::range};
  }
  return {StopKind::steps};
}

}  // namespace catena::workspace::detail
