// Floating-point Newton-Raphson on a square templated system, Jacobian from the dual type.
#pragma once

#include <Eigen/LU>
#include <array>
#include <cmath>

#include "catena/interval/jacobian.hpp"

namespace catena {

struct NewtonOptions {
  int max_iterations = 30;
  double step_tolerance = 1e-13;   // stop when |dx|_inf <= step_tolerance * (1 + |x|_inf)
  double residual_tolerance = 0.0; // and/or when |f|_inf <= residual_tolerance
  bool damped = false;             // halve the step while |f| does not decrease
};

struct NewtonResult {
  bool converged = false;
  int iterations = 0;
  double residual = 0.0;  // |f(x)|_inf at the returned x
};

template <System S>
  requires(S::M == S::N)
NewtonResult newton(const S& sys, std::array<double, S::N>& x, const NewtonOptions& opt = {}) {
  constexpr int N = S::N;
  Eigen::Matrix<double, N, 1> f;
  Eigen::Matrix<double, N, N> J;
  NewtonResult r;
  for (r.iterations = 0; r.iterations < opt.max_iterations; ++r.iterations) {
    evaluate_with_jacobian(sys, x, f, J);
    r.residual = f.template lpNorm<Eigen::Infinity>();
    if (!std::isfinite(r.residual)) return r;
    if (opt.residual_tolerance > 0.0 && r.residual <= opt.residual_tolerance) {
      r.converged = true;
      return r;
    }
    Eigen::PartialPivLU<Eigen::Matrix<double, N, N>> lu(J);
    const Eigen::Matrix<double, N, 1> dx = lu.solve(f);
    if (!dx.allFinite()) return r;
    double t = 1.0;
    std::array<double, N> xn;
    for (int half = 0; half < (opt.damped ? 30 : 1); ++half, t *= 0.5) {
      for (int k = 0; k < N; ++k) xn[k] = x[k] - t * dx(k);
      if (!opt.damped) break;
      const auto fn = evaluate(sys, xn);
      double nrm = 0.0;
      for (double v : fn) nrm = std::max(nrm, std::fabs(v));
      if (std::isfinite(nrm) && nrm < r.residual) break;
    }
    double xmax = 0.0;
    for (int k = 0; k < N; ++k) xmax = std::max(xmax, std::fabs(x[k]));
    x = xn;
    if (t * dx.template lpNorm<Eigen::Infinity>() <= opt.step_tolerance * (1.0 + xmax)) {
      r.residual = 0.0;
      for (double v : evaluate(sys, x)) r.residual = std::max(r.residual, std::fabs(v));
      r.converged = std::isfinite(r.residual);
      ++r.iterations;
      return r;
    }
  }
  return r;
}

}  // namespace catena
