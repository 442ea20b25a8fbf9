// The two proofs of the verifier, in any interval scalar I (Interval, MpfrInterval).
//
// point_test: exactly one zero of a square system in the box X = c + [-R, R] around the reported
//   values c, by Krawczyk or Hansen-Sengupta (solvers/krawczyk.hpp's operator) with c as the
//   centre and Y the inverse of the floating-point Jacobian at c. Nothing is refined first: a
//   reported value farther than R from the true solution is refused. The operator's image is the
//   enclosure; when it misses X in one component there is no zero in X at all.
//
// tube_test (parametric Krawczyk, as in certified parallelotope continuation): a family
//   F(u, s) = 0 (M equations, M + 1 unknowns, the unknown P is the parameter s), a parameter
//   interval S = [s0, s1] and the chord c(s) = w0 + g (s - s0) between two floating-point points
//   of the curve. With Y ~ J_u^-1 at the middle, for every s in S the Krawczyk operator of F(., s)
//   on c(s) + [-R, R] lies in c(s) + [-b, b] where
//       b = |Y G(S)| + |I - Y J_u(U)| R,   G(s) = F(c(s), s),   U = hull of the tube,
//   G(S) enclosed by the Taylor form G(s~) + G'(s~) h + G''(S) h^2/2 (nested duals: second order
//   small, since the chord follows the curve). b < R proves: for every s in S exactly one zero in
//   c(s) + [-R, R], lying in c(s) + [-b, b]; J_u is nonsingular over U, so these zeros form one
//   smooth curve without change of branch. The derivative of that curve, du/ds = -J_u^-1 F_s, is
//   enclosed over the tube as well (d with |Y F_s| + |C| d < d).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>

#include "catena/interval/rounding.hpp"
#include "catena/solvers/box.hpp"
#include "catena/solvers/krawczyk.hpp"

namespace catena::verify {

enum class Outcome {
  certified,
  no_solution,     // the operator misses the box: no zero there
  not_contracting, // neither proof nor exclusion
  singular,        // no approximate inverse of the Jacobian
  not_evaluable,   // unbounded enclosures (outside the domain)
};

inline const char* to_string(Outcome o) {
  switch (o) {
    case Outcome::certified: return "certified";
    case Outcome::no_solution: return "no solution in the box";
    case Outcome::not_contracting: return "the Krawczyk operator does not map the box into itself";
    case Outcome::singular: return "the Jacobian is numerically singular";
    case Outcome::not_evaluable: return "the equations are not bounded over the box";
  }
  return "?";
}

// c + [-r, r], outward.
template <class I>
I around(double c, double r) {
  return I(c) + I(-r, r);
}

template <class I, int N>
struct PointResult {
  Outcome outcome = Outcome::singular;
  Box<I, N> enclosure{};        // contains the zero (when certified)
  std::array<double, N> radius{};  // upper bounds of |zero - c| per component
};

template <class I, System S>
  requires(S::M == S::N)
PointResult<I, S::N> point_test(const S& sys, const std::array<double, S::N>& c,
                                const std::array<double, S::N>& R, RootTestMethod method) {
  constexpr int N = S::N;
  PointResult<I, N> r;
  Eigen::Matrix<double, N, 1> f0;
  Eigen::Matrix<double, N, N> J0;
  evaluate_with_jacobian(sys, c, f0, J0);
  const auto Y = approximate_inverse<N>(J0);
  if (!Y) return r;
  const Box<I, N> xt = point_box<I>(c);
  const Box<I, N> ft = enclose(sys, xt);
  Box<I, N> X;
  for (int k = 0; k < N; ++k) X[k] = around<I>(c[k], R[k]);
  Box<I, N> fX;
  IMat<I, N, N> JX;
  enclose_with_jacobian(sys, X, fX, JX);
  if (!bounded(ft) || !bounded(fX)) {
    r.outcome = Outcome::not_evaluable;
    return r;
  }
  bool ok = true;
  double contraction = 0.0;
  const Box<I, N> K = catena::detail::root_operator<I, N>(method, *Y, xt, ft, JX, X, false, ok, contraction);
  if (!bounded(K)) {
    r.outcome = Outcome::not_evaluable;
    return r;
  }
  bool inside = ok;
  for (int k = 0; k < N; ++k) {
    if (intersect(K[k], X[k]).is_empty()) {
      r.outcome = Outcome::no_solution;
      return r;
    }
    inside = inside && interior(K[k], X[k]);
  }
  if (!inside) {
    r.outcome = ok ? Outcome::not_contracting : Outcome::singular;
    return r;
  }
  r.outcome = Outcome::certified;
  r.enclosure = K;
  for (int k = 0; k < N; ++k) r.radius[k] = static_cast<double>(mag(K[k] - xt[k]));
  return r;
}

// J split at the parameter column P: the square rest Ju (M x M, columns in order) and column P.
template <class I, std::size_t M, std::size_t NU>
void split_parameter_column(const IMat<I, M, NU>& J, int P, IMat<I, M, M>& Ju, Box<I, M>& Jp) {
  for (std::size_t i = 0; i < M; ++i) {
    Jp[i] = J[i][P];
    for (std::size_t k = 0, j = 0; k < NU; ++k)
      if (int(k) != P) Ju[i][j++] = J[i][k];
  }
}

// The family's Jacobian over U, split at the parameter column P: J_u (M x M) and F_s.
template <class I, class Fam>
void parameter_split_jacobian(const Fam& fam, const Box<I, Fam::N>& U, int P, IMat<I, Fam::M, Fam::M>& Ju,
                              Box<I, Fam::M>& Fs) {
  Box<I, Fam::M> f;
  IMat<I, Fam::M, Fam::N> J;
  enclose_with_jacobian(fam, U, f, J);
  split_parameter_column(J, P, Ju, Fs);
}

// ---- the tube ------------------------------------------------------------------------------
template <class I, int NU>
struct Tube {
  static constexpr int M = NU - 1;
  Outcome outcome = Outcome::singular;
  int P = 0;               // index of the parameter among the family's unknowns
  double s0 = 0.0, s1 = 0.0;
  std::array<double, NU> w0{}, g{};  // chord: w0 + g (s - s0); w0[P] = s0, g[P] = 1
  std::array<double, NU> R{};        // uniqueness radius (0 at P)
  std::array<double, NU> b{};        // enclosure radius (0 at P)
  Box<I, NU> hull{};                 // the enclosure over S: c(S) + [-b, b], S at P
  Box<I, NU> derivative{};           // d u / d s over the tube (1 at P)

  // The chord at s, outward, in every unknown.
  Box<I, NU> centre(const I& s) const {
    Box<I, NU> c;
    for (int k = 0; k < NU; ++k) c[k] = k == P ? s : I(w0[k]) + I(g[k]) * (s - I(s0));
    return c;
  }
  // A box of the family's unknowns whose every point lies in the uniqueness region of the tube.
  bool holds(const Box<I, NU>& X) const {
    if (!subset(X[P], I(s0, s1))) return false;
    const Box<I, NU> c = centre(X[P]);
    for (int k = 0; k < NU; ++k)
      if (k != P && !interior(X[k] - c[k], I(-R[k], R[k]))) return false;
    return true;
  }
  // The tube's enclosure at one parameter value.
  Box<I, NU> at(double s) const {
    Box<I, NU> c = centre(I(s));
    for (int k = 0; k < NU; ++k)
      if (k != P) c[k] = c[k] + I(-b[k], b[k]);
    return c;
  }
};

template <int NU>
std::array<double, NU - 1> drop(const std::array<double, NU>& w, int P) {
  std::array<double, NU - 1> u;
  for (int k = 0, j = 0; k < NU; ++k)
    if (k != P) u[j++] = w[k];
  return u;
}

// w0, w1: floating-point points of the curve at s0 < s1 (w[P] = s).
template <class I, class Fam>
Tube<I, Fam::N> tube_test(const Fam& fam, int P, const std::array<double, Fam::N>& w0,
                          const std::array<double, Fam::N>& w1, double floor_rel = 1e-13) {
  constexpr int NU = Fam::N, M = Fam::M;
  static_assert(M == NU - 1);
  Tube<I, NU> t;
  t.P = P;
  t.s0 = w0[P];
  t.s1 = w1[P];
  t.w0 = w0;
  for (int k = 0; k < NU; ++k) t.g[k] = k == P ? 1.0 : (w1[k] - w0[k]) / (t.s1 - t.s0);
  const I S(t.s0, t.s1);
  const double sm = 0.5 * (t.s0 + t.s1);
  const I Sm(sm);

  // Y: inverse of J_u at the chord's middle (floating point).
  std::array<double, NU> wm;
  for (int k = 0; k < NU; ++k) wm[k] = k == P ? sm : w0[k] + t.g[k] * (sm - t.s0);
  Eigen::Matrix<double, M, 1> fm;
  Eigen::Matrix<double, M, NU> Jm;
  evaluate_with_jacobian(fam, wm, fm, Jm);
  Eigen::Matrix<double, M, M> Ju;
  for (int k = 0, j = 0; k < NU; ++k)
    if (k != P) Ju.col(j++) = Jm.col(k);
  const auto Y = approximate_inverse<M>(Ju);
  if (!Y) return t;

  // G(S) by the second-order Taylor form around the middle: G(s~) + G'(s~) h + G''(S) h^2 / 2,
  // h = S - s~ (G' at the point s~, G'' over S, both by the dual type; c is linear in s, so
  // G'' = F''[c', c'] and the dependency of the interval evaluation enters at third order only).
  using D1 = Dual<I, 1>;
  using D2 = Dual<D1, 1>;
  const Box<I, NU> cm = t.centre(Sm), cS = t.centre(S);
  std::array<D1, NU> xm;
  std::array<D2, NU> x2;
  for (int k = 0; k < NU; ++k) {
    xm[k] = D1(cm[k]);
    xm[k].v[0] = I(t.g[k]);
    D1 inner(cS[k]);
    inner.v[0] = I(t.g[k]);
    x2[k] = D2(inner);
    x2[k].v[0] = D1(I(t.g[k]));
  }
  std::array<D1, M> Gm;
  fam(xm, Gm);
  std::array<D2, M> G2;
  fam(x2, G2);
  const I h = S - Sm;
  const I h2 = sqr(h) * I(0.5);
  Box<I, M> G;
  for (int i = 0; i < M; ++i) G[i] = Gm[i].a + Gm[i].v[0] * h + G2[i].v[0].v[0] * h2;
  if (!bounded(G)) {
    t.outcome = Outcome::not_evaluable;
    return t;
  }
  const Box<I, M> z = times(*Y, G);
  std::array<double, M> zm;
  for (int i = 0; i < M; ++i) zm[i] = static_cast<double>(mag(z[i]));

  std::array<double, M> R;
  for (int i = 0, k = 0; k < NU; ++k)
    if (k != P) {
      R[i] = 4.0 * zm[i] + floor_rel * (1.0 + std::fabs(w0[k]) + std::fabs(w1[k]));
      ++i;
    }
  for (int attempt = 0; attempt < 3; ++attempt) {
    Box<I, NU> U = cS;
    for (int i = 0, k = 0; k < NU; ++k)
      if (k != P) U[k] = U[k] + I(-R[i], R[i]), ++i;
    IMat<I, M, M> JuU;
    Box<I, M> Fs;
    parameter_split_jacobian(fam, U, P, JuU, Fs);
    if (!bounded(Fs)) {
      t.outcome = Outcome::not_evaluable;
      return t;
    }
    const IMat<I, M, M> C = identity_minus(*Y, JuU);
    const std::array<double, M> CR = mag_times(C, R);
    std::array<double, M> b;
    bool inside = true;
    double grow = 0.0;
    for (int i = 0; i < M; ++i) {
      b[i] = rounding::add_up(zm[i], CR[i]);
      if (!(b[i] < R[i])) inside = false;
      grow = std::max(grow, b[i] / R[i]);
    }
    if (!inside) {
      if (!(grow < 8.0)) {
        t.outcome = Outcome::not_contracting;
        return t;
      }
      for (int i = 0; i < M; ++i) R[i] = std::max(R[i], 2.0 * b[i]);
      continue;
    }
    // Certified. The enclosure, then d u / d s: d = |Y Fs| + |C| d, by a few iterations.
    t.outcome = Outcome::certified;
    for (int i = 0, k = 0; k < NU; ++k) {
      if (k == P) continue;
      t.R[k] = R[i];
      t.b[k] = b[i];
      ++i;
    }
    t.hull = cS;
    for (int k = 0; k < NU; ++k)
      if (k != P) t.hull[k] = t.hull[k] + I(-t.b[k], t.b[k]);
    const Box<I, M> yfs = times(*Y, Fs);
    std::array<double, M> a, d;
    for (int i = 0; i < M; ++i) d[i] = a[i] = static_cast<double>(mag(yfs[i]));
    bool have_d = false;
    for (int it = 0; it < 30 && !have_d; ++it) {
      for (int i = 0; i < M; ++i) d[i] = d[i] * 1.0625 + 1e-300;
      const std::array<double, M> Cd = mag_times(C, d);
      have_d = true;
      std::array<double, M> nd;
      for (int i = 0; i < M; ++i) {
        nd[i] = rounding::add_up(a[i], Cd[i]);
        if (!(nd[i] < d[i])) have_d = false;
      }
      if (!have_d) d = nd;
    }
    for (int k = 0; k < NU; ++k) t.derivative[k] = I::entire();
    t.derivative[P] = I(1.0);
    if (have_d) {
      Box<I, M> dv;
      for (int i = 0; i < M; ++i) dv[i] = I(-d[i], d[i]);
      const Box<I, M> Cdv = times(C, dv);
      for (int i = 0, k = 0; k < NU; ++k)
        if (k != P) t.derivative[k] = intersect(-yfs[i] + Cdv[i], I(-d[i], d[i])), ++i;
    }
    return t;
  }
  t.outcome = Outcome::not_contracting;
  return t;
}

}  // namespace catena::verify
