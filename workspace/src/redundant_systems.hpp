// Private: the square systems of the extremal moves for n > 6 cables (paper IV-B).
//
//   MoveSystem<n, k, a>  the IK at C with the unstrained lengths (ideal cables: Fx) of k cables fixed (eliminated
//                        from the unknowns) and a leading constraints at their bound, with
//                        F = a + k - (n - 6) free pose coordinates (0 or 1, `free_axis`):
//                        x = (q without the k fixed L0, free coordinate), N = 3n - k + F,
//                        M = 2n + 6 + a. F = 0 is a move (pairs of fixed L0 for n = 8, a = 0);
//                        F = 1 lands on the bound of the next constraint; k = 0, a = n - 5 is the
//                        border system BorderSystem<n, n - 5>.
// The equations are the model's (ik_residuals, limit_residual): one source for every scalar.
// hessian_row_bounds gives the Kantorovich test its gamma from per-cable nested duals
// (robots/hessian_bound.hpp), as BorderSystem does: a fixed L0 is a constant (weight 0).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <type_traits>
#include <vector>

#include "catena/interval/interval.hpp"
#include "catena/robots/hessian_bound.hpp"
#include "catena/robots/model.hpp"
#include "catena/robots/systems.hpp"
#include "catena/solvers/box.hpp"
#include "catena/solvers/kantorovich.hpp"

namespace catena::workspace::detail {

template <int n, int k, int a>
struct MoveSystem {
  static constexpr int F = a + k - (n - 6);
  static_assert(F == 0 || F == 1, "MoveSystem: a + k must be n - 6 or n - 5");
  static constexpr int Q = 3 * n;
  static constexpr int N = Q - k + F;
  static constexpr int M = 2 * n + 6 + a;

  const CdprModel* model = nullptr;
  Eigen::Vector3d C = Eigen::Vector3d::Zero();
  int free_axis = 0;
  std::array<int, k> fixed{};  // increasing, 0-based
  std::array<double, k> L0{};  // their fixed values (L0, or Fx when offset = 0)
  // Which unknown of a fixed cable is fixed: 2 (L0, sagging cables: the paper's) or 0 (Fx, ideal
  // cables, whose L0 is the distance A_i B_i and whose freedom is in the tensions).
  int offset = 2;
  std::array<Limit, a> limits{};

  template <class T, std::size_t NN>
  std::array<T, Q> expand(const std::array<T, NN>& x) const {
    std::array<T, Q> q;
    for (int i = 0, u = 0, j = 0; i < Q; ++i) {
      if (j < k && i == 3 * fixed[j] + offset) {
        q[i] = T(L0[j++]);
      } else {
        q[i] = x[u++];
      }
    }
    return q;
  }
  // x from q (and the free coordinate when F = 1).
  std::array<double, N> reduce(const double* q, double free_value = 0.0) const {
    std::array<double, N> x{};
    for (int i = 0, u = 0, j = 0; i < Q; ++i) {
      if (j < k && i == 3 * fixed[j] + offset) {
        ++j;
      } else {
        x[u++] = q[i];
      }
    }
    if constexpr (F == 1) x[N - 1] = free_value;
    return x;
  }

  template <class T>
  void operator()(const std::array<T, N>& x, std::array<T, M>& f) const {
    const std::array<T, Q> q = expand(x);
    std::array<T, 3> p = {T(C.x()), T(C.y()), T(C.z())};
    if constexpr (F == 1) p[free_axis] = x[N - 1];
    model->ik_residuals(q.data(), p[0], p[1], p[2], f.data());
    for (int j = 0; j < a; ++j) f[2 * n + 6 + j] = model->limit_residual(limits[j], q.data());
  }

  // out_r >= sum_jk d_j d_k |d2 f_r / dx_j dx_k| over X: the per-cable bounds with weight 0 on
  // the fixed unknowns (constants) and on the pose coordinates that are not free.
  void hessian_row_bounds(const std::array<Interval, N>& X, const std::array<double, N>& d,
                          std::array<double, M>& out) const {
    const std::array<Interval, Q> q = expand(X);
    std::array<double, Q> w{};
    for (int i = 0, u = 0, j = 0; i < Q; ++i) {
      if (j < k && i == 3 * fixed[j] + offset) {
        ++j;  // fixed: weight 0
      } else {
        w[i] = d[u++];
      }
    }
    std::array<Interval, 3> p = {Interval(C.x()), Interval(C.y()), Interval(C.z())};
    std::array<double, 3> wp = {0.0, 0.0, 0.0};
    if constexpr (F == 1) {
      p[free_axis] = X[N - 1];
      wp[free_axis] = d[N - 1];
    }
    ik_hessian_rows(*model, [&](int i) {
      return cable_hessian_rows(*model, i, {q[3 * i], q[3 * i + 1], q[3 * i + 2], p[0], p[1], p[2]},
                                {w[3 * i], w[3 * i + 1], w[3 * i + 2], wp[0], wp[1], wp[2]});
    }, out.data());
    for (int j = 0; j < a; ++j) {
      const int c = limits[j].cable;
      out[2 * n + 6 + j] = limit_hessian_row(*model, limits[j], {q[3 * c], q[3 * c + 1], q[3 * c + 2]},
                                             {w[3 * c], w[3 * c + 1], w[3 * c + 2]});
    }
  }
};

// A square system with its rows multiplied by powers of two e_r: the same zeros (and Newton
// iterates, up to rounding), but the Kantorovich test sees other constants. Its gamma is the
// largest row sum of second derivatives, so without scaling the single most curved row (one
// catenary) sets gamma for all rows; scaled by the inverse of each row's own bound at the point,
// every row weighs 1 and beta pays only through the rows that matter to J^-1. For the COGIRO arcs
// this makes h = beta gamma eta about 80 times smaller at the same step.
template <class S>
struct RowScaled {
  static constexpr int N = S::N;
  static constexpr int M = S::M;
  S sys;
  std::array<double, M> e{};

  template <class T>
  void operator()(const std::array<T, N>& x, std::array<T, M>& f) const {
    sys(x, f);
    for (int r = 0; r < M; ++r) f[r] = f[r] * T(e[r]);
  }
  void hessian_row_bounds(const std::array<Interval, N>& X, const std::array<double, N>& d,
                          std::array<double, M>& out) const {
    sys.hessian_row_bounds(X, d, out);
    for (int r = 0; r < M; ++r) out[r] = rounding::mul_up(out[r], e[r]);  // e_r > 0, exact
  }
};

// The row weights for `sys` at z, with the unknowns scaled by `scale` (as the test scales them,
// powers of two): e_r = 2^-round(log2 g_r), g_r the row's second-derivative bound at z, floored at
// 1e-3 of the largest (a linear row gets the largest weight, not an unbounded one). Any positive
// weights are sound; these are only a good choice. Nothing to gain (all ones) when a bound is not
// finite. This is the definition, from the interval bound over the point box.
template <class S>
RowScaled<S> balance_rows_interval(const S& sys, const std::array<double, S::N>& z, const std::vector<double>& scale) {
  RowScaled<S> out{sys, {}};
  out.e.fill(1.0);
  std::array<Interval, S::N> X;
  std::array<double, S::N> d;
  for (int k = 0; k < S::N; ++k) {
    const double v = k < int(scale.size()) ? scale[k] : 1.0;
    d[k] = (v > 0.0 && std::isfinite(v)) ? std::exp2(std::round(std::log2(v))) : 1.0;
    X[k] = Interval(z[k]);
  }
  std::array<double, S::M> g;
  sys.hessian_row_bounds(X, d, g);
  double big = 0.0;
  for (double v : g) {
    if (!(v >= 0.0) || !std::isfinite(v)) return out;
    big = std::max(big, v);
  }
  if (!(big > 0.0)) return out;
  for (int r = 0; r < S::M; ++r) out.e[r] = std::exp2(-std::round(std::log2(std::max(g[r], 1e-3 * big))));
  return out;
}

template <class S>
struct IsArcSystem : std::false_type {};
template <int n, int k>
struct IsArcSystem<BorderSystem<n, k>> : std::bool_constant<BorderSystem<n, k>::F == 1> {};

// The same weights. For an arc (BorderSystem, one free coordinate) from the rows' second
// derivatives at z in double, summed as hessian_row_bounds sums them (per cable, nested
// Dual<double, 4>; the equilibrium rows over the cables): about 18 times cheaper than the interval
// bound over the point box, a third of a certified step's time on COGIRO, and within ~1e-12 of it
// (2.3e-12 at worst over the 73150 rows of the COGIRO arcs' vertices). The powers of two are then
// the same, except where a row's log2 lies within 1e-6 of a rounding boundary: there, and where a
// value is not finite, the interval weights are taken. Other systems: the interval weights.
template <class S>
RowScaled<S> balance_rows(const S& sys, const std::array<double, S::N>& z, const std::vector<double>& scale) {
  if constexpr (!IsArcSystem<S>::value) {
    return balance_rows_interval(sys, z, scale);
  } else {
    constexpr int N = S::N, M = S::M, n = (N - 1) / 3, k = M - 2 * n - 6, Q = 3 * n;
    std::array<double, N> d;
    for (int c = 0; c < N; ++c) {
      const double v = c < int(scale.size()) ? scale[c] : 1.0;
      d[c] = (v > 0.0 && std::isfinite(v)) ? std::exp2(std::round(std::log2(v))) : 1.0;
    }
    using D1 = Dual<double, 4>;
    using D2 = Dual<D1, 4>;
    const CdprModel& m = *sys.model;
    auto weighted = [](const D2& t, const std::array<double, 4>& w) {
      double s = 0.0;
      for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b) s += w[a] * w[b] * std::fabs(t.v[a].v[b]);
      return s;
    };
    std::array<D2, 3> p = {D2(sys.C.x()), D2(sys.C.y()), D2(sys.C.z())};
    p[sys.free_axis] = D2::variable(D1::variable(z[Q], 3), 3);
    std::array<D2, Q> q;
    std::array<double, M> g{};
    double wrench[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    for (int i = 0; i < n; ++i) {
      for (int c = 0; c < 3; ++c) q[3 * i + c] = D2::variable(D1::variable(z[3 * i + c], c), c);
      D2 t[8];
      m.cable_terms(i, q[3 * i], q[3 * i + 1], q[3 * i + 2], p[0], p[1], p[2], t);
      const std::array<double, 4> w = {d[3 * i], d[3 * i + 1], d[3 * i + 2], d[Q]};
      g[2 * i] = weighted(t[0], w);
      g[2 * i + 1] = weighted(t[1], w);
      for (int r = 0; r < 6; ++r) wrench[r] += weighted(t[2 + r], w);
    }
    for (int r = 0; r < 6; ++r) g[2 * n + r] = std::fabs(1.0 / m.weight()) * wrench[r];
    for (int j = 0; j < k; ++j) {
      const int c = sys.limits[j].cable;
      g[2 * n + 6 + j] = weighted(m.limit_residual(sys.limits[j], q.data()), {d[3 * c], d[3 * c + 1], d[3 * c + 2], 0.0});
    }
    double big = 0.0;
    for (double v : g) {
      if (!(v >= 0.0) || !std::isfinite(v)) return balance_rows_interval(sys, z, scale);
      big = std::max(big, v);
    }
    if (!(big > 0.0)) return balance_rows_interval(sys, z, scale);
    RowScaled<S> out{sys, {}};
    for (int r = 0; r < M; ++r) {
      const double l = std::log2(std::max(g[r], 1e-3 * big));
      if (!(std::fabs(l - std::floor(l) - 0.5) > 1e-6)) return balance_rows_interval(sys, z, scale);
      out.e[r] = std::exp2(-std::round(l));
    }
    return out;
  }
}

// The Kantorovich test of an arc (balanced_step: kantorovich(balance_rows(BorderSystem<n, n - 5>))
// runs on ScaledSystem<RowScaled<...>> and encloses f and J at the point with Dual<Interval, N>
// over all N = 3n + 1 unknowns, although cable i's terms depend on 4 of them (Fx_i, Fz_i, L0_i
// and the free coordinate) and a limit on 3: a fifth of that test's time on COGIRO. This overload,
// found by argument-dependent lookup (RowScaled is declared here) and chosen as the more
// constrained one, evaluates each cable's terms and each limit in Dual<Interval, 4> and assembles
// the rows as CdprModel::ik_residuals, BorderSystem, RowScaled and ScaledSystem do, in
// Dual<Interval, N> with the same operations in the same order: the derivatives it leaves out are
// exact zeros there, so f and J are the same intervals (tests/workspace_redundant compares them).
template <class S>
struct ScaledArcTraits : std::false_type {};
template <int n_, int k_>
struct ScaledArcTraits<ScaledSystem<RowScaled<BorderSystem<n_, k_>>>>
    : std::bool_constant<BorderSystem<n_, k_>::F == 1> {
  static constexpr int n = n_, k = k_;
};

template <class I, System S>
  requires(std::is_same_v<I, Interval> && ScaledArcTraits<S>::value)
void enclose_with_jacobian(const S& g, const Box<I, S::N>& Z, Box<I, S::M>& f, IMat<I, S::M, S::N>& J) {
  constexpr int n = ScaledArcTraits<S>::n, k = ScaledArcTraits<S>::k, N = S::N, M = S::M, Q = 3 * n;
  using D = Dual<Interval, N>;
  using D4 = Dual<Interval, 4>;
  const auto& arc = g.sys.sys;  // BorderSystem<n, k>
  const CdprModel& m = *arc.model;
  // ScaledSystem: x = D z; per cable, unknowns 0..2 are its q and 3 the free coordinate.
  auto x_of = [&](int column, int slot) { return D4::variable(Z[column], slot) * g.d[column]; };
  std::array<D4, 3> p = {D4(arc.C.x()), D4(arc.C.y()), D4(arc.C.z())};
  p[arc.free_axis] = x_of(Q, 3);
  auto widen = [&](const D4& a, int i) {
    D w(a.a);
    for (int c = 0; c < 3; ++c) w.v[3 * i + c] = a.v[c];
    w.v[Q] = a.v[3];
    return w;
  };
  std::array<D, M> fd;
  // CdprModel::ik_residuals.
  const double s = 1.0 / m.weight();
  D wrench[6] = {D(m.f_ext.x()), D(m.f_ext.y()), D(m.f_ext.z()), D(m.m_ext.x()), D(m.m_ext.y()), D(m.m_ext.z())};
  std::array<D4, Q> q;
  for (int i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c) q[3 * i + c] = x_of(3 * i + c, c);
    D4 t[8];
    m.cable_terms(i, q[3 * i], q[3 * i + 1], q[3 * i + 2], p[0], p[1], p[2], t);
    fd[2 * i] = widen(t[0], i);
    fd[2 * i + 1] = widen(t[1], i);
    for (int r = 0; r < 6; ++r) wrench[r] = wrench[r] + widen(t[2 + r], i);
  }
  for (int r = 0; r < 6; ++r) fd[2 * n + r] = wrench[r] * s;
  // BorderSystem: the leading constraints (each reads its cable's q only).
  for (int j = 0; j < k; ++j) fd[2 * n + 6 + j] = widen(m.limit_residual(arc.limits[j], q.data()), arc.limits[j].cable);
  // RowScaled.
  for (int r = 0; r < M; ++r) fd[r] = fd[r] * D(g.sys.e[r]);
  for (int i = 0; i < M; ++i) {
    f[i] = fd[i].a;
    for (int c = 0; c < N; ++c) J[i][c] = fd[i].v[c];
  }
}

}  // namespace catena::workspace::detail
