// Private: the certified continuation step on balanced rows, and its predictors.
//
// balanced_step is the certified branch of continuation_step (step.hpp), with two changes that
// make the steps longer and the failed tests fewer (the proof is the same Kantorovich test):
// - the test runs on the system with balanced rows (balance_rows: the same zeros, each row's
//   second-derivative bound 1 at the predicted point), where h = beta gamma eta is much smaller;
// - the step follows from the test's h: the predictor's error eta grows like eps^order, so a test
//   failing with h > 1/2 is retried at eps (0.25 / h)^(1/order), between eps / 8 and eps / 2,
//   instead of eps / 2; and `next` is the step that would give h = 0.25 at the new point, between
//   half and three times this one.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "catena/workspace/step.hpp"
#include "redundant_systems.hpp"

namespace catena::workspace::detail {

// predict(eps) is the predicted point at p + eps (tangent_predictor, hermite_predictor).
template <class Make, class Predict, std::size_t NN>
StepResult<NN> balanced_step(const Make& make, double p, const std::array<double, NN>& z, const Predict& predict,
                             double order, double eps0, const std::vector<double>& floor, const StepOptions& opt,
                             double& next) {
  constexpr int N = int(NN);
  throw_if_cancelled(opt);
  StepResult<NN> r;
  const std::vector<double> scale = unknown_scale(z, floor);
  auto factor = [&](double h, double lo, double hi) { return std::clamp(std::pow(0.25 / h, 1.0 / order), lo, hi); };
  for (double eps = eps0; std::fabs(eps) >= opt.eps_min;) {
    const std::array<double, N> zp = predict(eps);
    const auto sys = make(p + eps);
    KantorovichOptions ko;
    ko.scale = scale;
    ko.widen_uniqueness = false;
    const KantorovichResult kr = kantorovich(balance_rows(sys, zp, scale), zp, ko);
    ++r.tests;
    if (!kr.certified()) {
      eps *= kr.status == KantorovichStatus::HTooLarge && kr.h > 0.0 && std::isfinite(kr.h)
                 ? factor(kr.h, 0.125, 0.5)
                 : 0.5;
      continue;
    }
    std::array<double, N> zn = zp;
    const NewtonResult nr = newton(sys, zn, opt.newton);
    if (!nr.converged) {
      eps *= 0.5;
      continue;
    }
    r.ok = true;
    r.certified = in_kantorovich_ball(zn, zp, scale, kr.r0);
    r.r0 = kr.r0;
    r.eps = eps;
    r.z = zn;
    next = std::fabs(eps) * (kr.h > 0.0 ? factor(kr.h, 0.5, 3.0) : 3.0);
    return r;
  }
  r.singular = true;
  return r;
}

// The first-order predictor z + eps dz/dp.
template <std::size_t NN>
auto tangent_predictor(const std::array<double, NN>& z, const Eigen::Matrix<double, int(NN), 1>& dz) {
  return [&z, &dz](double eps) {
    std::array<double, NN> zp;
    for (std::size_t k = 0; k < NN; ++k) zp[k] = z[k] + eps * dz(int(k));
    return zp;
  };
}

// The cubic through the previous point and this one with their tangents (Hermite), evaluated at
// p1 + eps: its error is z''''/24 (p - p0)^2 (p - p1)^2, of fourth order, where the tangent alone
// leaves eps^2 z'' / 2.
template <std::size_t NN>
auto hermite_predictor(double p0, const std::array<double, NN>& z0, const Eigen::Matrix<double, int(NN), 1>& d0,
                       double p1, const std::array<double, NN>& z1, const Eigen::Matrix<double, int(NN), 1>& d1) {
  return [p0, p1, &z0, &d0, &z1, &d1](double eps) {
    const double h = p1 - p0, s = (p1 + eps - p0) / h, s2 = s * s, s3 = s2 * s;
    const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
    std::array<double, NN> zp;
    for (std::size_t k = 0; k < NN; ++k)
      zp[k] = h00 * z0[k] + h10 * h * d0(int(k)) + h01 * z1[k] + h11 * h * d1(int(k));
    return zp;
  };
}

}  // namespace catena::workspace::detail
