// Small square systems with known zeros, and an MPFR Newton that finds their true zeros.
#pragma once

#include <array>
#include <cmath>
#include <vector>

#include "catena/interval/scalar.hpp"
#include "catena/interval/jacobian.hpp"
#include "mp_real.hpp"

namespace catena::test {

// x^2 + y^2 = r^2, x = y: zeros (+-r/sqrt2, +-r/sqrt2).
struct Circle {
  static constexpr int M = 2, N = 2;
  double r = 2.0;
  template <class T>
  void operator()(const std::array<T, 2>& x, std::array<T, 2>& f) const {
    f[0] = x[0] * x[0] + x[1] * x[1] - r * r;
    f[1] = x[0] - x[1];
  }
};

// exp(x) + y = 2.1, x^2 + y^2 = 1 (transcendental, no closed-form zero).
struct ExpCircle {
  static constexpr int M = 2, N = 2;
  template <class T>
  void operator()(const std::array<T, 2>& x, std::array<T, 2>& f) const {
    using std::exp;
    f[0] = exp(x[0]) + x[1] - 2.1;
    f[1] = x[0] * x[0] + x[1] * x[1] - 1.0;
  }
};

// (x - 1)^2 = c, y = 0: a double zero for c = 0, two close simple zeros for small c > 0, none
// for c < 0.
struct NearDouble {
  static constexpr int M = 2, N = 2;
  double c = 0.0;
  template <class T>
  void operator()(const std::array<T, 2>& x, std::array<T, 2>& f) const {
    f[0] = (x[0] - 1.0) * (x[0] - 1.0) - c;
    f[1] = x[1] + 0.5 * x[0] * x[1];
  }
};

// Newton in 256-bit MPFR from x0; returns the zero (to ~1e-70) of the same templated system.
template <System S>
std::array<MpReal, S::N> mp_newton(const S& sys, const std::array<double, S::N>& x0, int iters = 40) {
  constexpr int N = S::N;
  using D = Dual<MpReal, N>;
  std::array<MpReal, N> x;
  for (int k = 0; k < N; ++k) x[k] = MpReal(x0[k]);
  for (int it = 0; it < iters; ++it) {
    std::array<D, N> xd;
    for (int k = 0; k < N; ++k) xd[k] = D::variable(x[k], k);
    std::array<D, N> fd;
    sys(xd, fd);
    // Gaussian elimination with partial pivoting on [J | f].
    std::vector<std::vector<MpReal>> A(N, std::vector<MpReal>(N + 1));
    for (int i = 0; i < N; ++i) {
      for (int k = 0; k < N; ++k) A[i][k] = fd[i].v[k];
      A[i][N] = fd[i].a;
    }
    for (int c = 0; c < N; ++c) {
      int p = c;
      for (int i = c + 1; i < N; ++i)
        if (abs(A[p][c]) < abs(A[i][c])) p = i;
      std::swap(A[p], A[c]);
      for (int i = c + 1; i < N; ++i) {
        const MpReal m = A[i][c] / A[c][c];
        for (int k = c; k <= N; ++k) A[i][k] -= m * A[c][k];
      }
    }
    for (int i = N - 1; i >= 0; --i) {
      MpReal s = A[i][N];
      for (int k = i + 1; k < N; ++k) s -= A[i][k] * A[k][N];
      A[i][N] = s / A[i][i];
    }
    for (int k = 0; k < N; ++k) x[k] -= A[k][N];
  }
  return x;
}

}  // namespace catena::test
