// The Kantorovich test (Tapia's form, docs: shared/notes/model.md) and the paper's step helper.
//
// For a square system F at a point x0, with inf-norms throughout:
//   beta  >= |J(x0)^-1|          from an approximate inverse Y with delta = |I - Y J(x0)| < 1:
//                                |J^-1| <= |Y| / (1 - delta)
//   eta   >= |J(x0)^-1 F(x0)|    <= |Y F(x0)| / (1 - delta)
//   gamma >= sup |D2 F| over the ball B(x0, R) (nested duals in interval arithmetic), a Lipschitz
//            constant of J there: |J(x) - J(y)| <= max_i sum_jk |d2 F_i / dx_j dx_k| |x - y|.
// If h = beta gamma eta <= 1/2 and r0 = 2 eta / (1 + sqrt(1 - 2h)) <= R, F has a zero x* with
// |x* - x0| <= r0, it is the only zero in B(x0, min(R, r1)), r1 = (1 + sqrt(1 - 2h)) / (beta gamma),
// and Newton from x0 converges to it. Every constant is an upper bound rounded up (r1 rounded down).
//
// The inf-norm mixes units (newtons and metres in the IK): `scale` gives each unknown a typical
// size d_k, and the test runs on G(z) = F(D z); radii are then in the scaled norm |D^-1 (x - x0)|.
// Scales are rounded to powers of two so that D z is exact.
#pragma once

#include <array>
#include <cmath>
#include <type_traits>
#include <vector>

#include "catena/solvers/box.hpp"
#include "catena/solvers/newton.hpp"

namespace catena {

enum class KantorovichStatus {
  Certified,
  Singular,        // no approximate inverse, or |I - Y J(x0)| >= 1
  NotEvaluable,    // F, J or D2F unbounded at x0 or over the ball (outside the domain)
  HTooLarge,       // h > 1/2
  BallTooSmall,    // r0 > R even after enlarging the ball
};

struct KantorovichOptions {
  double radius = 0.0;            // R; 0 chooses it: first 2 eta, then the uniqueness radius
  bool widen_uniqueness = true;   // retry with R = r1 to report a larger uniqueness ball
  std::vector<double> scale;      // d_k > 0 per unknown; empty means 1
};

struct KantorovichResult {
  KantorovichStatus status = KantorovichStatus::Singular;
  bool certified() const { return status == KantorovichStatus::Certified; }
  double beta = 0.0, eta = 0.0, gamma = 0.0, h = 0.0;
  double radius = 0.0;      // R, the ball over which gamma holds
  double r0 = 0.0;          // the zero lies within r0 of x0 (scaled inf-norm)
  double r_unique = 0.0;    // and is the only zero within r_unique
};

inline const char* to_string(KantorovichStatus s) {
  switch (s) {
    case KantorovichStatus::Certified: return "certified";
    case KantorovichStatus::Singular: return "singular Jacobian";
    case KantorovichStatus::NotEvaluable: return "not evaluable";
    case KantorovichStatus::HTooLarge: return "h > 1/2";
    case KantorovichStatus::BallTooSmall: return "r0 exceeds the Lipschitz ball";
  }
  return "?";
}

// A system may bound its second derivatives itself, from structure that nested duals cannot see
// (robots/hessian_bound.hpp: per-cable terms): out_i >= sum_jk d_j d_k |d2 F_i / dx_j dx_k| over X.
template <class S>
concept HasHessianRowBounds =
    requires(const S& s, const Box<Interval, S::N>& X, const std::array<double, S::N>& d,
             std::array<double, S::M>& out) { s.hessian_row_bounds(X, d, out); };

// G(z) = F(D z) with D diagonal; d_k are powers of two so that D z is exact in every scalar.
template <System S>
struct ScaledSystem {
  static constexpr int M = S::M;
  static constexpr int N = S::N;
  const S& sys;
  std::array<double, N> d;

  ScaledSystem(const S& s, const std::vector<double>& scale) : sys(s) {
    for (int k = 0; k < N; ++k) {
      const double v = k < int(scale.size()) ? scale[k] : 1.0;
      d[k] = (v > 0.0 && std::isfinite(v)) ? std::exp2(std::round(std::log2(v))) : 1.0;
    }
  }
  template <class T>
  void operator()(const std::array<T, N>& z, std::array<T, M>& f) const {
    std::array<T, N> x;
    for (int k = 0; k < N; ++k) x[k] = z[k] * d[k];
    sys(x, f);
  }
  // d2 G / dz_j dz_k = d_j d_k d2 F / dx_j dx_k at x = D z.
  void hessian_row_bounds(const std::array<Interval, N>& Z, const std::array<double, N>& w,
                          std::array<double, M>& out) const
    requires HasHessianRowBounds<S>
  {
    std::array<Interval, N> X;
    std::array<double, N> dw;
    for (int k = 0; k < N; ++k) {
      X[k] = Z[k] * Interval(d[k]);  // exact: d_k is a power of two
      dw[k] = rounding::mul_up(w[k], d[k]);
    }
    sys.hessian_row_bounds(X, dw, out);
  }
};

// An upper bound of max_i sum_jk |d2 F_i / dx_j dx_k| over the box X, or inf, from nested duals.
// One Hessian column j at a time (the outer dual seeds x_j only): a scalar holds 2 (N + 1)
// intervals instead of (N + 1)^2, so an evaluation needs no more stack than a first-order one.
// A full nested dual of a 37-unknown system is about 23 kB a scalar, more than an OpenMP
// worker's stack holds in the system's temporaries.
template <System S>
double nested_second_derivative_bound(const S& sys, const Box<Interval, S::N>& X) {
  constexpr int N = S::N, M = S::M;
  using D1 = Dual<Interval, N>;
  using D2 = Dual<D1, 1>;
  std::array<double, M> rows{};
  std::array<D2, N> xd;
  std::array<D2, M> fd;
  for (int j = 0; j < N; ++j) {
    for (int k = 0; k < N; ++k) {
      xd[k] = D2(D1::variable(X[k], k));
      if (k == j) xd[k].v[0] = D1(Interval(1.0));
    }
    sys(xd, fd);
    for (int i = 0; i < M; ++i)
      for (int k = 0; k < N; ++k) {
        const Interval& v = fd[i].v[0].v[k];  // d2 F_i / dx_j dx_k
        if (v.is_empty()) return rounding::kInf;
        rows[i] = rounding::add_up(rows[i], mag(v));
      }
  }
  double best = 0.0;
  for (double r : rows) best = std::max(best, r);
  return std::isfinite(best) ? best : rounding::kInf;
}

// gamma over X: the system's own row bounds when it has them, else nested duals.
template <System S>
double second_derivative_bound(const S& sys, const Box<Interval, S::N>& X) {
  if constexpr (HasHessianRowBounds<S>) {
    std::array<double, S::N> d;
    d.fill(1.0);
    std::array<double, S::M> rows;
    sys.hessian_row_bounds(X, d, rows);
    double best = 0.0;
    for (double r : rows) {
      if (!(r >= 0.0) || !std::isfinite(r)) return rounding::kInf;  // NaN or inf: not bounded
      best = std::max(best, r);
    }
    return best;
  } else {
    return nested_second_derivative_bound(sys, X);
  }
}

namespace detail {

// The test on an already scaled system at z0.
template <System S>
KantorovichResult kantorovich_unscaled(const S& sys, const std::array<double, S::N>& z0,
                                       const KantorovichOptions& opt) {
  using namespace rounding;
  constexpr int N = S::N;
  KantorovichResult r;

  Box<Interval, N> f;
  IMat<Interval, N, N> J;
  enclose_with_jacobian(sys, point_box<Interval>(z0), f, J);
  if (!bounded(f) || norm_inf_upper(J) == kInf) {
    r.status = KantorovichStatus::NotEvaluable;
    return r;
  }
  const auto Y = approximate_inverse<N>(mid_matrix(J));
  if (!Y) return r;  // Singular
  const double delta = norm_inf_upper(identity_minus(*Y, J));
  if (!(delta < 1.0)) return r;
  const double one_minus = sub_down(1.0, delta);
  double ny = 0.0;
  for (int i = 0; i < N; ++i) {
    double s = 0.0;
    for (int j = 0; j < N; ++j) s = add_up(s, std::fabs((*Y)(i, j)));
    ny = std::max(ny, s);
  }
  r.beta = div_up(ny, one_minus);
  double nyf = 0.0;
  for (const Interval& v : times(*Y, f)) nyf = std::max(nyf, mag(v));
  r.eta = div_up(nyf, one_minus);

  auto attempt = [&](double R) {
    r.radius = R;
    Box<Interval, N> ball;
    for (int k = 0; k < N; ++k) ball[k] = Interval(sub_down(z0[k], R), add_up(z0[k], R));
    r.gamma = second_derivative_bound(sys, ball);
    if (r.gamma == kInf) return KantorovichStatus::NotEvaluable;
    const double bg = mul_up(r.beta, r.gamma);
    r.h = mul_up(bg, r.eta);
    if (!(r.h <= 0.5)) return KantorovichStatus::HTooLarge;
    const double s_lo = sqrt_down(sub_down(1.0, mul_up(2.0, r.h)));
    r.r0 = div_up(mul_up(2.0, r.eta), add_down(1.0, s_lo));
    const double r1 = bg == 0.0 ? kInf : div_down(add_down(1.0, s_lo), bg);
    r.r_unique = std::min(R, r1);
    if (!(r.r0 <= R)) return KantorovichStatus::BallTooSmall;
    return KantorovichStatus::Certified;
  };

  if (opt.radius > 0.0) {
    r.status = attempt(opt.radius);
    return r;
  }
  // h <= 1/2 implies r0 <= 2 eta: the smallest ball that can work. A zero residual still needs a
  // ball of positive radius for uniqueness.
  double R = std::max(mul_up(2.0, r.eta), 1e-300);
  r.status = attempt(R);
  if (r.status != KantorovichStatus::Certified || !opt.widen_uniqueness) return r;
  const KantorovichResult first = r;
  const double bg = mul_up(r.beta, r.gamma);
  const double R2 = bg == 0.0 ? 1e6 * std::max(R, 1.0) : div_down(1.0, bg);  // about r1
  if (R2 > R && attempt(R2) == KantorovichStatus::Certified && r.r_unique > first.r_unique) {
    r.status = KantorovichStatus::Certified;
    return r;
  }
  return first;
}

}  // namespace detail

// The Kantorovich test of F at x0.
template <System S>
  requires(S::M == S::N)
KantorovichResult kantorovich(const S& sys, const std::array<double, S::N>& x0,
                              const KantorovichOptions& opt = {}) {
  if (opt.scale.empty()) return detail::kantorovich_unscaled(sys, x0, opt);
  const ScaledSystem<S> g(sys, opt.scale);
  std::array<double, S::N> z0;
  for (int k = 0; k < S::N; ++k) z0[k] = x0[k] / g.d[k];  // exact: d_k is a power of two
  return detail::kantorovich_unscaled(g, z0, opt);
}

// ---- the step helper of the paper --------------------------------------------------------------
// `make(p)` builds the square system for the parameter value p (the fixed pose coordinate).
// From the solution x at p, the largest eps in {eps0, eps0/2, eps0/4, ...} with |eps| >= eps_min
// such that the Kantorovich test of make(p + eps) at x0 = x certifies: then Newton from x converges
// to the unique zero near x, and x_next is that zero (floating-point Newton from x).
struct KantorovichStepOptions {
  double eps_min = 1e-9;
  int max_halvings = 60;
  KantorovichOptions test;
  NewtonOptions newton;
};

template <std::size_t N>
struct KantorovichStep {
  bool certified = false;
  double eps = 0.0;               // the step taken (0 when none certified)
  int halvings = 0;
  KantorovichResult test;         // the certifying test (or the last failed one)
  std::array<double, N> x_next{};
  bool newton_converged = false;  // floating-point Newton reached the zero
  bool newton_in_ball = false;    // and stayed within r0 of x (plus rounding slack)
};

template <class Make, std::size_t N>
KantorovichStep<N> kantorovich_step(const Make& make, double p, const std::array<double, N>& x,
                                    double eps0, const KantorovichStepOptions& opt = {}) {
  using S = std::decay_t<std::invoke_result_t<const Make&, double>>;
  static_assert(S::N == int(N) && S::M == int(N), "make(p) must build a square system in x");
  KantorovichStep<N> st;
  st.x_next = x;
  double eps = eps0;
  for (int k = 0; k <= opt.max_halvings && std::fabs(eps) >= opt.eps_min; ++k, eps *= 0.5) {
    st.halvings = k;
    const S sys = make(p + eps);
    st.test = kantorovich(sys, x, opt.test);
    if (!st.test.certified()) continue;
    st.certified = true;
    st.eps = eps;
    const NewtonResult nr = newton(sys, st.x_next, opt.newton);
    st.newton_converged = nr.converged;
    double dist = 0.0, xmax = 0.0;
    for (std::size_t i = 0; i < N; ++i) {
      const double d = i < opt.test.scale.size() && opt.test.scale[i] > 0
                           ? std::exp2(std::round(std::log2(opt.test.scale[i])))
                           : 1.0;
      dist = std::max(dist, std::fabs(st.x_next[i] - x[i]) / d);
      xmax = std::max(xmax, std::fabs(x[i]) / d);
    }
    st.newton_in_ball = dist <= st.test.r0 * (1.0 + 1e-9) + 1e-12 * (1.0 + xmax);
    return st;
  }
  return st;
}

}  // namespace catena
