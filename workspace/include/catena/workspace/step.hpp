// One continuation step along a one-parameter family of square systems F_p(z) = 0, p the fixed
// pose coordinate: predictor z + eps dz/dp (+ eps^2/2 d2z/dp2 from the previous point when known), then either the Kantorovich test of F_{p+eps} at
// the predicted point (certified mode: the largest eps in eps0, eps0/2, ... that passes), or a
// plain Newton with halving (--float). Newton then refines the predicted point; in certified mode
// the step counts as certified only if Newton stayed within the ball r0 of the theorem.
#pragma once

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <vector>

#include "catena/report/cancelled.hpp"
#include "catena/solvers/kantorovich.hpp"
#include "catena/solvers/newton.hpp"

namespace catena::workspace {

struct StepOptions {
  bool certify = true;
  double eps_min = 1e-6;  // below this a failing test means a singularity
  double eps_max = 0.25;
  NewtonOptions newton{.max_iterations = 30, .step_tolerance = 1e-14};
  std::function<bool()> cancelled;  // polled before each step: true throws Cancelled
};

inline void throw_if_cancelled(const StepOptions& opt) {
  if (opt.cancelled && opt.cancelled()) throw Cancelled();
}

template <std::size_t N>
struct StepResult {
  bool ok = false;         // a new point was computed
  bool certified = false;  // ... and proven by Kantorovich
  bool singular = false;   // no step above eps_min could be taken
  double eps = 0.0;
  std::array<double, N> z{};
  int tests = 0;           // Kantorovich tests run
  double r0 = 0.0;
};

// Typical sizes of the unknowns (powers of two are taken by the test).
template <std::size_t N>
std::vector<double> unknown_scale(const std::array<double, N>& z, const std::vector<double>& floor) {
  std::vector<double> s(N);
  for (std::size_t k = 0; k < N; ++k) s[k] = std::max(std::fabs(z[k]), k < floor.size() ? floor[k] : 1.0);
  return s;
}

// dz/dp = -J^-1 dF/dp, dF/dp by a central difference (only a predictor, never used in a proof).
template <class Make, std::size_t NN>
Eigen::Matrix<double, int(NN), 1> parameter_derivative(const Make& make, double p, const std::array<double, NN>& z) {
  constexpr int N = int(NN);
  using S = std::decay_t<decltype(make(p))>;
  static_assert(S::N == N && S::M == N);
  Eigen::Matrix<double, N, 1> f;
  Eigen::Matrix<double, N, N> J;
  evaluate_with_jacobian(make(p), z, f, J);
  const double h = 1e-6 * (1.0 + std::fabs(p));
  const auto fp = evaluate(make(p + h), z);
  const auto fm = evaluate(make(p - h), z);
  Eigen::Matrix<double, N, 1> dF;
  for (int i = 0; i < N; ++i) dF(i) = (fp[i] - fm[i]) / (2.0 * h);
  Eigen::PartialPivLU<Eigen::Matrix<double, N, N>> lu(J);
  return -lu.solve(dF);
}

// Whether Newton's point zn lies in the ball of radius r0 around the tested point zp, in the
// test's scaled unknowns (scale rounded to powers of two, as the test rounds it): then zn
// approximates the zero the test proved, and the step counts as certified.
template <std::size_t N>
bool in_kantorovich_ball(const std::array<double, N>& zn, const std::array<double, N>& zp,
                         const std::vector<double>& scale, double r0) {
  double dist = 0.0;
  for (std::size_t k = 0; k < N; ++k) {
    const double d = std::exp2(std::round(std::log2(scale[k])));
    dist = std::max(dist, std::fabs(zn[k] - zp[k]) / d);
  }
  return dist <= r0 * (1.0 + 1e-9) + 1e-13;
}

template <class Make, std::size_t NN>
StepResult<NN> continuation_step(const Make& make, double p, const std::array<double, NN>& z,
                                 const Eigen::Matrix<double, int(NN), 1>& dzdp, double eps0,
                                 const std::vector<double>& floor, const StepOptions& opt,
                                 const Eigen::Matrix<double, int(NN), 1>* d2zdp2 = nullptr) {
  constexpr int N = int(NN);
  throw_if_cancelled(opt);
  StepResult<NN> r;
  const std::vector<double> scale = unknown_scale(z, floor);
  for (double eps = eps0; std::fabs(eps) >= opt.eps_min; eps *= 0.5) {
    std::array<double, N> zp;
    for (int k = 0; k < N; ++k) zp[k] = z[k] + eps * dzdp(k) + (d2zdp2 ? 0.5 * eps * eps * (*d2zdp2)(k) : 0.0);
    const auto sys = make(p + eps);
    if (opt.certify) {
      KantorovichOptions ko;
      ko.scale = scale;
      ko.widen_uniqueness = false;
      const KantorovichResult kr = kantorovich(sys, zp, ko);
      ++r.tests;
      if (!kr.certified()) continue;
      std::array<double, N> zn = zp;
      const NewtonResult nr = newton(sys, zn, opt.newton);
      if (!nr.converged) continue;
      r.ok = true;
      r.certified = in_kantorovich_ball(zn, zp, scale, kr.r0);
      r.r0 = kr.r0;
      r.eps = eps;
      r.z = zn;
      return r;
    }
    std::array<double, N> zn = zp;
    const NewtonResult nr = newton(sys, zn, opt.newton);
    if (!nr.converged) continue;
    // A jump far beyond the predictor is a switch of branch: refuse it.
    double dist = 0.0, move = 0.0;
    for (int k = 0; k < N; ++k) {
      const double d = scale[k];
      dist = std::max(dist, std::fabs(zn[k] - zp[k]) / d);
      move = std::max(move, std::fabs(zp[k] - z[k]) / d);
    }
    if (dist > 0.5 * move + 1e-3) continue;
    r.ok = true;
    r.eps = eps;
    r.z = zn;
    return r;
  }
  r.singular = true;
  return r;
}

// The step after a certified continuation_step: double it after a step whose first test passed;
// hold it after one that needed halvings (doubling again would fail the test again: two tests per
// step instead of 1.5).
inline double next_step(double eps, int tests, double eps_max) {
  return std::min(tests > 1 ? std::fabs(eps) : 2.0 * std::fabs(eps), eps_max);
}

}  // namespace catena::workspace
