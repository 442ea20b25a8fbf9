// Boxes and enclosures of a system over a box, in any interval scalar I.
//
// Everything here is written against the free functions every interval type of catena provides
// (Interval now, MpfrInterval for verify/): arithmetic, I(double), mid, rad, mag, hull, intersect,
// interior, is_empty(). Matrices are plain arrays so that no Eigen traits are needed for I.
#pragma once

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <type_traits>

#include "catena/interval/interval.hpp"
#include "catena/interval/jacobian.hpp"

namespace catena {

template <class I, int N>
using Box = std::array<I, N>;

// A double near the middle of x (Interval's mid is a double; other types convert to Interval).
inline double mid_double(const Interval& x) { return mid(x); }
template <class I>
double mid_double(const I& x) {
  return mid(to_interval(x));
}
template <class I, int M, int N>
using IMat = std::array<std::array<I, N>, M>;

// F(X) and an enclosure of its Jacobian over X (forward mode, Dual<I, N>).
template <class I, System S>
void enclose_with_jacobian(const S& sys, const Box<I, S::N>& X, Box<I, S::M>& f,
                           IMat<I, S::M, S::N>& J) {
  using D = Dual<I, S::N>;
  std::array<D, S::N> xd;
  for (int k = 0; k < S::N; ++k) xd[k] = D::variable(X[k], k);
  std::array<D, S::M> fd;
  sys(xd, fd);
  for (int i = 0; i < S::M; ++i) {
    f[i] = fd[i].a;
    for (int k = 0; k < S::N; ++k) J[i][k] = fd[i].v[k];
  }
}

template <class I, System S>
Box<I, S::M> enclose(const S& sys, const Box<I, S::N>& X) {
  Box<I, S::M> f;
  sys(X, f);
  return f;
}

template <class I, std::size_t N>
Box<I, int(N)> point_box(const std::array<double, N>& x) {
  Box<I, int(N)> X;
  for (std::size_t k = 0; k < N; ++k) X[k] = I(x[k]);
  return X;
}

template <class I, std::size_t N>
std::array<double, N> midpoint(const std::array<I, N>& X) {
  std::array<double, N> x;
  for (std::size_t k = 0; k < N; ++k) x[k] = mid_double(X[k]);
  return x;
}

// A usable enclosure: every component non-empty and bounded.
template <class I, std::size_t N>
bool bounded(const std::array<I, N>& X) {
  for (const I& x : X)
    if (x.is_empty() || !std::isfinite(static_cast<double>(mag(x)))) return false;
  return true;
}

template <class I, std::size_t N>
bool subset(const std::array<I, N>& A, const std::array<I, N>& B) {
  for (std::size_t k = 0; k < N; ++k)
    if (!subset(A[k], B[k])) return false;
  return true;
}

template <class I, std::size_t N>
bool overlap(const std::array<I, N>& A, const std::array<I, N>& B) {
  for (std::size_t k = 0; k < N; ++k)
    if (intersect(A[k], B[k]).is_empty()) return false;
  return true;
}

template <class I, std::size_t N>
double max_width(const std::array<I, N>& X) {
  double w = 0.0;
  for (const I& x : X) w = std::max(w, 2.0 * static_cast<double>(rad(x)));
  return w;
}

// Infinity norm of an interval matrix, rounded up.
template <class I, std::size_t M, std::size_t N>
double norm_inf_upper(const std::array<std::array<I, N>, M>& A) {
  double best = 0.0;
  for (std::size_t i = 0; i < M; ++i) {
    double s = 0.0;
    for (std::size_t j = 0; j < N; ++j) s = rounding::add_up(s, static_cast<double>(mag(A[i][j])));
    best = std::max(best, s);
  }
  return best;
}

// |A| r rounded up, for an interval matrix A (or one of magnitudes, doubles >= 0) and r >= 0. A
// zero r_j leaves column j out: an unbounded A_ij times 0 counts 0, not NaN.
template <class E, std::size_t M, std::size_t N>
std::array<double, M> mag_times(const std::array<std::array<E, N>, M>& A, const std::array<double, N>& r) {
  std::array<double, M> out{};
  for (std::size_t i = 0; i < M; ++i) {
    double s = 0.0;
    for (std::size_t j = 0; j < N; ++j) {
      if (r[j] == 0.0) continue;
      double a;
      if constexpr (std::is_floating_point_v<E>) a = A[i][j];
      else a = static_cast<double>(mag(A[i][j]));
      s = rounding::add_up(s, rounding::mul_up(a, r[j]));
    }
    out[i] = s;
  }
  return out;
}

// An approximate inverse of a double matrix, or nothing when it is numerically singular.
template <int N>
std::optional<Eigen::Matrix<double, N, N>> approximate_inverse(const Eigen::Matrix<double, N, N>& A) {
  if (!A.allFinite()) return std::nullopt;
  Eigen::FullPivLU<Eigen::Matrix<double, N, N>> lu(A);
  if (!lu.isInvertible()) return std::nullopt;
  // solve(I) rather than inverse(), and the reciprocal 1-norm condition number from Y itself rather
  // than lu.rcond(): both Eigen paths trip GCC 12 -Wmaybe-uninitialized false positives
  // (ConditionEstimator.h at N = 19, the copy of FullPivLU in Inverse<> at N = 2).
  const Eigen::Matrix<double, N, N> Y = lu.solve(Eigen::Matrix<double, N, N>::Identity());
  if (!Y.allFinite()) return std::nullopt;
  const double rcond = 1.0 / (A.cwiseAbs().colwise().sum().maxCoeff() * Y.cwiseAbs().colwise().sum().maxCoeff());
  if (!(rcond >= 1e-15)) return std::nullopt;
  return Y;
}

// Y F and I - Y A for a double Y and interval F, A: the preconditioned quantities of Krawczyk.
template <class I, std::size_t N>
std::array<I, N> times(const Eigen::Matrix<double, int(N), int(N)>& Y, const std::array<I, N>& v) {
  std::array<I, N> r;
  for (int i = 0; i < int(N); ++i) {
    I s(0.0);
    for (int j = 0; j < int(N); ++j) s += I(Y(i, j)) * v[j];
    r[i] = s;
  }
  return r;
}
namespace detail {

// I - Y A for Interval A in midpoint-radius form: A = Ac +- Ar, so Y A = Y Ac +- |Y| Ar exactly (Y is a
// point matrix, nothing is overestimated), and the three products are plain double products (Eigen),
// N^3 multiply-adds instead of N^3 interval products with directed rounding.
// Why it is rigorous without a rounding mode: an n-term dot product evaluated in round-to-nearest, in
// any order and with or without fma, is within gamma_n sum |a_j b_j| + n eta of the exact one
// (gamma_n = n u / (1 - n u), u = 2^-53; eta covers underflow; Higham, Accuracy and Stability, 3.1).
// So |P - Y Ac| <= g |Y| |Ac| with g >= gamma_n, and the computed |Y| |Ac|, |Y| Ar are themselves
// inflated by (1 + g) before use. Returns false when an entry is not finite (the caller then falls
// back to interval products, which handle infinities).
template <std::size_t N>
bool identity_minus_midrad(const Eigen::Matrix<double, int(N), int(N)>& Y,
                           const std::array<std::array<Interval, N>, N>& A,
                           std::array<std::array<Interval, N>, N>& C) {
  using namespace rounding;
  using Mat = Eigen::Matrix<double, int(N), int(N)>;
  Mat Ac, Ar;
  for (int j = 0; j < int(N); ++j)
    for (int k = 0; k < int(N); ++k) {
      const Interval& a = A[j][k];
      if (a.is_empty() || !std::isfinite(a.lo()) || !std::isfinite(a.hi())) return false;
      const double c = 0.5 * a.lo() + 0.5 * a.hi();  // any double in [lo, hi] will do
      Ac(j, k) = c;
      Ar(j, k) = std::max(sub_up(a.hi(), c), sub_up(c, a.lo()));
    }
  const Mat Ya = Y.cwiseAbs();
  const Mat P = Y * Ac;
  const Mat T = Ya * Ac.cwiseAbs();
  const Mat R = Ya * Ar;
  if (!P.allFinite() || !T.allFinite() || !R.allFinite()) return false;
  // g = 1.01 n u >= gamma_n for n u <= 1e-2; eta = n 2^-1060 is far above n times the smallest
  // subnormal, i.e. above any underflow loss of an n-term dot product.
  const double g = mul_up(1.01 * double(N), 0x1p-53);
  const double eta = mul_up(double(N), 0x1p-1060);
  const double one_g = add_up(1.0, g);
  for (int i = 0; i < int(N); ++i)
    for (int k = 0; k < int(N); ++k) {
      const double t = add_up(mul_up(T(i, k), one_g), eta);  // >= exact (|Y| |Ac|)_ik
      const double r = add_up(mul_up(R(i, k), one_g), eta);  // >= exact (|Y| Ar)_ik
      const double rad = add_up(add_up(mul_up(g, t), eta), r);
      const double d = i == k ? 1.0 : 0.0;
      C[i][k] = Interval(sub_down(sub_down(d, P(i, k)), rad), add_up(sub_up(d, P(i, k)), rad));
    }
  return true;
}

}  // namespace detail

template <class I, std::size_t N>
std::array<std::array<I, N>, N> identity_minus_intervals(const Eigen::Matrix<double, int(N), int(N)>& Y,
                                                         const std::array<std::array<I, N>, N>& A) {
  std::array<std::array<I, N>, N> C;
  for (int i = 0; i < int(N); ++i)
    for (int k = 0; k < int(N); ++k) {
      I s(i == k ? 1.0 : 0.0);
      for (int j = 0; j < int(N); ++j) s -= I(Y(i, j)) * A[j][k];
      C[i][k] = s;
    }
  return C;
}
template <class I, std::size_t N>
std::array<std::array<I, N>, N> identity_minus(const Eigen::Matrix<double, int(N), int(N)>& Y,
                                               const std::array<std::array<I, N>, N>& A) {
  std::array<std::array<I, N>, N> C;
  if constexpr (std::is_same_v<I, Interval>) {
    if (detail::identity_minus_midrad<N>(Y, A, C)) return C;
  }
  return identity_minus_intervals(Y, A);
}
template <class I, std::size_t N>
std::array<std::array<I, N>, N> times(const Eigen::Matrix<double, int(N), int(N)>& Y,
                                      const std::array<std::array<I, N>, N>& A) {
  std::array<std::array<I, N>, N> C;
  for (int i = 0; i < int(N); ++i)
    for (int k = 0; k < int(N); ++k) {
      I s(0.0);
      for (int j = 0; j < int(N); ++j) s += I(Y(i, j)) * A[j][k];
      C[i][k] = s;
    }
  return C;
}
template <class I, std::size_t N>
std::array<I, N> times(const std::array<std::array<I, N>, N>& A, const std::array<I, N>& v) {
  std::array<I, N> r;
  for (std::size_t i = 0; i < N; ++i) {
    I s(0.0);
    for (std::size_t j = 0; j < N; ++j) s += A[i][j] * v[j];
    r[i] = s;
  }
  return r;
}

// The midpoint matrix of an interval matrix, as doubles.
template <class I, std::size_t M, std::size_t N>
Eigen::Matrix<double, int(M), int(N)> mid_matrix(const std::array<std::array<I, N>, M>& A) {
  Eigen::Matrix<double, int(M), int(N)> m;
  for (int i = 0; i < int(M); ++i)
    for (int j = 0; j < int(N); ++j) m(i, j) = mid_double(A[i][j]);
  return m;
}

}  // namespace catena
