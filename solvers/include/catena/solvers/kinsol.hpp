// SUNDIALS KINSOL (Newton with a line search, dense LU) on a square system: the fallback of
// the floating-point solvers when plain Newton fails from a poor initial guess.
//
//   kinsol_solve(sys, x, options)   sys a square System (interval/jacobian.hpp); its Jacobian
//                                   from the dual type. x: initial guess in, solution out.
//   kinsol_solve(n, x, f, jac, options)   the same with callbacks (dense, column-major J).
//
// Floating point only: nothing here is certified.
#pragma once

#include <Eigen/Core>
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "catena/interval/jacobian.hpp"

namespace catena {

struct KinsolOptions {
  int max_iterations = 200;
  double residual_tolerance = 1e-12;  // stop when |fscale * f|_inf <= this
  double step_tolerance = 1e-15;      // stop when the scaled step is below this (a stall)
  bool line_search = true;            // KIN_LINESEARCH, else plain KIN_NONE
  std::vector<double> x_scale;        // typical magnitudes of x (default max(1, |x0_i|))
  std::vector<double> f_scale;        // typical magnitudes of f (default 1)
};

struct KinsolResult {
  bool converged = false;
  int iterations = 0;
  double residual = 0.0;  // |f(x)|_inf at the returned x (unscaled)
  int flag = 0;           // KINSol's return flag
  std::string message;    // its meaning, for reports
};

// f(x) into f; return false where the system is not defined (KINSOL then shortens the step).
using KinsolResidual = std::function<bool(const double* x, double* f)>;
// J(x) (n x n, column-major) into J.
using KinsolJacobian = std::function<bool(const double* x, double* J)>;

KinsolResult kinsol_solve(int n, double* x, const KinsolResidual& f, const KinsolJacobian& jac,
                          const KinsolOptions& opt = {});

template <System S>
  requires(S::M == S::N)
KinsolResult kinsol_solve(const S& sys, std::array<double, S::N>& x, const KinsolOptions& opt = {}) {
  constexpr int N = S::N;
  auto residual = [&sys](const double* u, double* f) {
    std::array<double, N> xu, fu;
    for (int k = 0; k < N; ++k) xu[k] = u[k];
    sys(xu, fu);
    for (int k = 0; k < N; ++k) {
      f[k] = fu[k];
      if (!std::isfinite(f[k])) return false;
    }
    return true;
  };
  auto jacobian = [&sys](const double* u, double* J) {
    std::array<double, N> xu;
    for (int k = 0; k < N; ++k) xu[k] = u[k];
    Eigen::Matrix<double, N, 1> f;
    Eigen::Matrix<double, N, N> Jm;
    evaluate_with_jacobian(sys, xu, f, Jm);
    Eigen::Map<Eigen::Matrix<double, N, N>> out(J);  // both column-major
    out = Jm;
    return Jm.allFinite();
  };
  return kinsol_solve(N, x.data(), residual, jacobian, opt);
}

}  // namespace catena
