// The min-max multipliers along an arc of n - 5 leading constraints (n > 6), from the arc's own
// tubes, in any interval scalar I (Interval, MpfrInterval).
//
// At a point (q, X) of the arc the first-order conditions of min over the IK variety of
// max_j v_j (KktFamily<n, n - 5>, robots/kkt_systems.hpp: v_j = sign_j * limit residual_j) are
// the 3n stationarity rows
//     scale * (sum_j lambda_j grad_q v_j + J_q^T mu) = 0,   lambda_1 = 1 - sum lam,
// LINEAR in m = (mu[2n + 6], lam[n - 6]): A(q, X) m = b(q, X), a square 3n x 3n system. Over a box
// U of (q, X) holding the curve (a tube's enclosure over its parameter range, or over a sub-range)
// A and b are enclosed with the dual type (cable by cable: linear; the whole family with m as
// the dual's variables: linear_generic; either way A is the exact derivative, over U), and the interval Krawczyk operator for linear systems
//     K = m~ - Y (A m~ - b) + (I - Y A)(M - m~),   m~ = Y mid(b), Y ~ mid(A)^-1,
// inside the interior of a box M around m~ proves every A of the enclosure regular and its
// solution in K: the multipliers of every curve point in U are unique and enclosed. No second
// curve is traced and nothing needs identifying: the points are the arc's.
//
// Along the curve, A(u(s)) m(s) = b(u(s)) gives A m' = -(d/ds rows)(u, m) u' (the rows' derivative
// along u' with m held fixed): with u' enclosed over U (J_u u' = -F_s of the arc's family, the
// same solver) and m in its enclosure, the same Krawczyk (interval right-hand side) encloses m',
// hence d lambda / ds over the part.
#pragma once

#include <array>
#include <optional>

#include "catena/interval/dual.hpp"
#include "catena/interval/rounding.hpp"
#include "catena/robots/kkt_systems.hpp"
#include "catena/solvers/box.hpp"

namespace catena::verify::detail {

// A x = b for an interval matrix A and interval vectors b (Krawczyk, above). One Y and G = I - Y A
// serve every right-hand side. The box M = m~ + [-e, e] is scaled by a positive vector v with
// |G| v <= theta v, theta < 1 (a few power iterations on |G|): the stationarity matrix mixes
// newtons, metres and platform weights, and |G| has a spectral radius far below its infinity
// norm (0.04 against 5 over a 1 cm tube of COGIRO). The proof is the inclusion K in int(M) alone:
// it makes Y and every A of the enclosure nonsingular and puts every solution in K.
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
    const std::array<double, N> Gv = mag_product(v_);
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
  // |G| v, rounded up.
  std::array<double, N> mag_product(const std::array<double, N>& v) const {
    std::array<double, N> out{};
    for (int i = 0; i < N; ++i) {
      double s = 0.0;
      for (int j = 0; j < N; ++j) s = rounding::add_up(s, rounding::mul_up(Gm_[i][j], v[j]));
      out[i] = s;
    }
    return out;
  }
  IMat<I, N, N> A_{};
  std::optional<Eigen::Matrix<double, N, N>> Y_;
  IMat<I, N, N> G_{};
  std::array<std::array<double, N>, N> Gm_{};
  std::array<double, N> v_{};
  double theta_ = 2.0;
};

template <class I, int n>
struct ArcMultipliers {
  static constexpr int k = n - 5, Q = 3 * n, R = 2 * n + 6, C = R + k - 1;
  static_assert(C == Q, "the stationarity system is square for n - 5 active constraints");
  using Fam = KktFamily<n, k>;
  Fam fam;  // limits, signs, scale, z, model: as the tracer's KKT family of the arc

  struct Linear {
    IMat<I, Q, C> A{};
    Box<I, Q> b{};
  };
  // A and b over the box u (3n + 2: q, x, y), cable by cable. Row 3i + c is d/dq_{3i+c} of
  // mu . IK + sum_j lambda_j v_j, and q_{3i..3i+2} enter only cable i's terms (CdprModel::
  // cable_terms, the source of the IK residuals) and its constraints: their gradients in
  // Dual<I, 3> over u are that row's coefficients of mu and lam, exactly as kkt_residuals
  // writes the rows (scale, 1 / (m g) on the equilibrium multipliers, lambda_1 = 1 - sum lam).
  // About 25 times cheaper than linear_generic, which gets the same rows from the whole family
  // in Dual<I, C>; tests/verify asserts both enclose the exact A and b.
  Linear linear(const I* u) const {
    using D = Dual<I, 3>;
    const CdprModel& model = *fam.model;
    const double s = 1.0 / model.weight();
    const double scale = fam.scale;
    const D x(u[Q]), y(u[Q + 1]), z{I(fam.z)};
    Linear L;
    for (int i = 0; i < n; ++i) {
      const D Fx = D::variable(u[3 * i], 0), Fz = D::variable(u[3 * i + 1], 1), L0 = D::variable(u[3 * i + 2], 2);
      D t[8];
      model.cable_terms(i, Fx, Fz, L0, x, y, z, t);
      std::array<D, k> g{};  // sign_j grad v_j, for the constraints on cable i
      std::array<bool, k> on{};
      for (int j = 0; j < k; ++j) {
        if (fam.limits[j].cable != i) continue;
        std::array<D, Q> qd;  // limit_residual reads q by index: only cable i's entries vary
        for (int c = 0; c < Q; ++c) qd[c] = D(u[c]);
        qd[3 * i] = Fx;
        qd[3 * i + 1] = Fz;
        qd[3 * i + 2] = L0;
        g[j] = model.limit_residual(fam.limits[j], qd.data()) * fam.sign[j];
        on[j] = true;
      }
      for (int c = 0; c < 3; ++c) {
        const int r = 3 * i + c;
        L.A[r][2 * i] = t[0].v[c] * scale;
        L.A[r][2 * i + 1] = t[1].v[c] * scale;
        for (int e = 0; e < 6; ++e) L.A[r][2 * n + e] = (t[2 + e].v[c] * s) * scale;
        // lambda_1 = 1 - sum lam: its gradient goes to b and, negated, to every lam column.
        const I g1 = on[0] ? g[0].v[c] : I(0.0);
        L.b[r] = -(g1 * scale);
        for (int j = 1; j < k; ++j) L.A[r][R + j - 1] = ((on[j] ? g[j].v[c] : I(0.0)) - g1) * scale;
      }
    }
    return L;
  }
  // The same A and b from the whole family with m as the dual's variables: A is the exact
  // derivative of the rows, evaluated over u (the reference for linear).
  Linear linear_generic(const I* u) const {
    using T = Dual<I, C>;
    std::array<T, Fam::N> w;
    for (int i = 0; i < Q + 2; ++i) w[i] = T(u[i]);
    for (int c = 0; c < C; ++c) w[Fam::MU + c] = T::variable(I(0.0), c);
    std::array<T, Fam::M> f;
    fam(w, f);
    constexpr int S = R + k;  // the stationarity rows
    Linear L;
    for (int r = 0; r < Q; ++r) {
      L.b[r] = -f[S + r].a;
      for (int c = 0; c < C; ++c) L.A[r][c] = f[S + r].v[c];
    }
    return L;
  }
  // The rows' derivative along du (3n + 2) with m = (mu, lam) held at its enclosure, over u.
  Box<I, Q> rate(const I* u, const I* du, const Box<I, C>& m) const {
    using T = Dual<I, 1>;
    std::array<T, Fam::N> w;
    for (int i = 0; i < Q + 2; ++i) {
      w[i] = T(u[i]);
      w[i].v[0] = du[i];
    }
    for (int c = 0; c < C; ++c) w[Fam::MU + c] = T(m[c]);
    std::array<T, Fam::M> f;
    fam(w, f);
    Box<I, Q> d;
    for (int r = 0; r < Q; ++r) d[r] = f[R + k + r].v[0];
    return d;
  }
  static std::array<I, k> lambdas(const Box<I, C>& m) { return kkt_lambdas_of<n, k>(m.data() + R); }
};

}  // namespace catena::verify::detail
