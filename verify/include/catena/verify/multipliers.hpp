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
// the dual's variables: linear_generic; either way A is the exact derivative, over U), and the
// interval Krawczyk operator for linear systems (solvers/linear.hpp) proves every A of the
// enclosure regular and encloses its solution: the multipliers of every curve point in U are
// unique and enclosed. No second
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
#include "catena/solvers/linear.hpp"

namespace catena::verify::detail {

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
