// The interval linear solve, in any interval scalar I (Interval, MpfrInterval).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <optional>

#include "catena/interval/rounding.hpp"
#include "catena/solvers/box.hpp"

namespace catena {

// A x = b for an interval matrix A and interval vectors b: the Krawczyk operator for linear systems
//     K = x~ - Y (A x~ - b) + (I - Y A)(X - x~),   x~ = Y mid(b), Y ~ mid(A)^-1.
// One Y and G = I - Y A serve every right-hand side. The box X = x~ + [-e, e] is scaled by a
// positive vector v with |G| v <= theta v, theta < 1 (a few power iterations on |G|): in a system
// that mixes units, as the min-max stationarity rows mix newtons, metres and platform weights,
// |G| has a spectral radius far below its infinity norm (0.04 against 5 over a 1 cm tube of
// COGIRO). The proof is the inclusion K in int(X) alone: it makes Y and every A of the
// enclosure nonsingular and puts every solution in K.
template <class I, int N>
class IntervalLinear {
 public:
  explicit IntervalLinear(const IMat<I, N, N>& A) : A_(A) {
    for (const auto& row : A)
      if (!bounded(row)) return;
    Y_ = approximate_inverse<N>(mid_matrix(A));
    if (!Y_) return;
    G_ = identity_minus(*Y_, A);
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j) Gm_[i][j] = static_cast<double>(mag(G_[i][j]));
    // v: power iterations on |G| from 1, floored so that no component vanishes.
    v_.fill(1.0);
    for (int it = 0; it < 30; ++it) {
      std::array<double, N> w{};
      double top = 0.0;
      for (int i = 0; i < N; ++i) {
        for (int j = 0; j < N; ++j) w[i] += Gm_[i][j] * v_[j];
        top = std::max(top, w[i]);
      }
      if (!(top > 0.0) || !std::isfinite(top)) break;
      for (int i = 0; i < N; ++i) v_[i] = std::max(w[i] / top, 1e-6);
    }
    // theta >= max_i (|G| v)_i / v_i, rounded up.
    const std::array<double, N> Gv = mag_times(Gm_, v_);
    theta_ = 0.0;
    for (int i = 0; i < N; ++i) theta_ = std::max(theta_, rounding::div_up(Gv[i], v_[i]));
  }
  // A scaling that contracts: the proof of a solve can succeed.
  bool regular() const { return Y_.has_value() && theta_ < 1.0; }

  std::optional<Box<I, N>> solve(const Box<I, N>& b) const {
    if (!regular() || !bounded(b)) return std::nullopt;
    Eigen::Matrix<double, N, 1> bm;
    for (int k = 0; k < N; ++k) bm(k) = mid_double(b[k]);
    const Eigen::Matrix<double, N, 1> xm = *Y_ * bm;
    Box<I, N> xt;
    for (int k = 0; k < N; ++k) xt[k] = I(xm(k));
    Box<I, N> r = times(A_, xt);
    for (int k = 0; k < N; ++k) r[k] = r[k] - b[k];
    const Box<I, N> Yr = times(*Y_, r);
    // e = alpha v with |Y r| + theta e < e: alpha above max_i |Y r|_i / ((1 - theta) v_i).
    const double gap = rounding::sub_down(1.0, theta_);
    double alpha = 0.0;
    for (int k = 0; k < N; ++k)
      alpha = std::max(alpha, rounding::div_up(static_cast<double>(mag(Yr[k])), rounding::mul_down(gap, v_[k])));
    alpha = rounding::add_up(rounding::mul_up(1.1, alpha), 1e-300);
    if (!std::isfinite(alpha)) return std::nullopt;
    Box<I, N> E, K;
    for (int k = 0; k < N; ++k) {
      const double e = rounding::mul_up(alpha, v_[k]);
      E[k] = I(-e, e);
    }
    const Box<I, N> GE = times(G_, E);
    for (int k = 0; k < N; ++k) {
      K[k] = xt[k] - Yr[k] + GE[k];
      if (!interior(K[k], xt[k] + E[k])) return std::nullopt;
    }
    return K;
  }

 private:
  IMat<I, N, N> A_{};
  std::optional<Eigen::Matrix<double, N, N>> Y_;
  IMat<I, N, N> G_{};
  std::array<std::array<double, N>, N> Gm_{};
  std::array<double, N> v_{};
  double theta_ = 2.0;
};

// The sign of det A for a double matrix A, proven: Gaussian elimination in interval arithmetic
// with partial pivoting (largest magnitude); none when a pivot's enclosure contains 0.
template <int N>
std::optional<int> determinant_sign(const Eigen::Matrix<double, N, N>& A) {
  IMat<Interval, N, N> U;
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) U[i][j] = Interval(A(i, j));
  int sign = 1;
  for (int k = 0; k < N; ++k) {
    int p = k;
    for (int i = k + 1; i < N; ++i)
      if (mig(U[i][k]) > mig(U[p][k])) p = i;
    if (!(mig(U[p][k]) > 0.0)) return std::nullopt;
    if (p != k) {
      std::swap(U[p], U[k]);
      sign = -sign;
    }
    if (U[k][k].hi() < 0.0) sign = -sign;
    for (int i = k + 1; i < N; ++i) {
      const Interval l = U[i][k] / U[k][k];
      for (int j = k + 1; j < N; ++j) U[i][j] -= l * U[k][j];
    }
  }
  return sign;
}

}  // namespace catena
