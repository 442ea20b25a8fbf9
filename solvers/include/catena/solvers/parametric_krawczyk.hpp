// Krawczyk's test for a family F(u, p) = 0 over a box of parameters p, in any interval scalar I.
//
// The family has M equations and N = M + P unknowns, the M unknowns u first and the P parameters
// p last. Given a point (u0, p0) near the family's zero set, its slope G (M x P, ~ du/dp there)
// and curvature H (~ d2u/dp2, the P (P + 1) / 2 entries j <= k of each unknown), the chord
// c(p) = u0 + G h + h^T H h / 2 with h = p - p0, a radius R > 0 (M) and Y ~ J_u(u0, p0)^-1: for every p
// of the box Pb, Krawczyk's operator of F(., p) on X_p = c(p) + [-R, R] around c(p) is
//     K(p) = c(p) - Y F(c(p), p) + (I - Y J_u(X_p, p)) (X_p - c(p))  in  c(p) + [-b, b],
//     b = |Y Phi| + |I - Y J_u(U)| R,
// with U = c(Pb) + [-R, R] (every X_p lies in it) and Phi an enclosure of F(c(p), p) over Pb
// (below: a second-order Taylor form, of third order in h when H is the zero set's curvature).
// The term |I - Y J_u(U)| R is bounded by a centred form
// instead of the natural enclosure of J_u over U, whose width the chord's spread over the cell
// (G times the cell's size) would dominate: the family must offer hessian_row_bounds (the
// robots' systems do). b < R in every component proves, for every p of Pb, exactly one zero of
// F(., p) in X_p, lying in c(p) + [-b, b]. Since then |I - Y J| R < R for every Jacobian J over the boxes, the spectral
// radius of I - Y J is below 1, Y J has eigenvalues of positive real part and det(Y J) > 0: the
// sign of det J_u is that of det Y over the whole cell (one sheet of the zero set).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <optional>

#include "catena/interval/dual.hpp"
#include "catena/solvers/box.hpp"

namespace catena {

enum class ParametricOutcome {
  certified,
  no_contraction,  // b >= R in some component
  singular,        // no approximate inverse of J_u(u0, p0)
  not_evaluable,   // unbounded enclosures over U
};

template <class I, int M, int P>
struct ParametricCertificate {
  ParametricOutcome outcome = ParametricOutcome::singular;
  std::array<double, M> b{};   // enclosure radius around the chord (certified)
  // The parts of b, upper bounds: b = yphi + Cmag R (what a caller sizes R from).
  std::array<double, M> yphi{};
  Eigen::Matrix<double, M, M> Cmag = Eigen::Matrix<double, M, M>::Zero();
  Box<I, M> enclosure{};       // c(Pb) + [-b, b]: every zero of the family over Pb
  Eigen::Matrix<double, M, M> Y = Eigen::Matrix<double, M, M>::Zero();
};

// The packed index of the symmetric pair (j, k) among P (P + 1) / 2 entries.
template <int P>
constexpr int sym_index(int j, int k) {
  if (j > k) std::swap(j, k);
  return j * P - j * (j - 1) / 2 + (k - j);
}

template <int M, int P>
using Curvature = std::array<std::array<double, P*(P + 1) / 2>, M>;

// The chord over the parameter box, outward: c(Pb) and its derivatives dc/dp_j(Pb).
template <class I, int M, int P>
Box<I, M> chord(const std::array<double, M>& u0, const std::array<std::array<double, P>, M>& G,
                const Curvature<M, P>& H, const Box<I, P>& h) {
  Box<I, M> c;
  for (int i = 0; i < M; ++i) {
    I s(u0[i]);
    for (int j = 0; j < P; ++j) {
      s += I(G[i][j]) * h[j];
      s += I(0.5 * H[i][sym_index<P>(j, j)]) * sqr(h[j]);
      for (int k = j + 1; k < P; ++k) s += I(H[i][sym_index<P>(j, k)]) * (h[j] * h[k]);
    }
    c[i] = s;
  }
  return c;
}
template <class I, int M, int P>
I chord_slope(const std::array<std::array<double, P>, M>& G, const Curvature<M, P>& H, const Box<I, P>& h, int i,
              int j) {
  I s(G[i][j]);
  for (int k = 0; k < P; ++k) s += I(H[i][sym_index<P>(j, k)]) * h[k];
  return s;
}

// What the test computes before it knows R: Y, |Y Phi| and I - Y Jc depend on the chord and the
// parameter box only. A caller that searches for the smallest R that contracts prepares once and
// tests each R (parametric_test); parametric_krawczyk does both.
template <class I, int M, int P>
struct ParametricPreparation {
  ParametricOutcome outcome = ParametricOutcome::singular;  // certified: ready for parametric_test
  Eigen::Matrix<double, M, M> Y = Eigen::Matrix<double, M, M>::Zero();
  std::array<double, M> yphi{};
  IMat<I, M, M> C{};  // I - Y Jc
  Box<I, M> c{};      // the chord over Pb
  Box<I, P> Pb{};
};

template <class I, System Fam, int P>
  requires(Fam::N == Fam::M + P)
ParametricPreparation<I, Fam::M, P> parametric_prepare(const Fam& fam, const std::array<double, Fam::M>& u0,
                                                       const std::array<std::array<double, P>, Fam::M>& G,
                                                       const Curvature<Fam::M, P>& H,
                                                       const std::array<double, P>& p0, const Box<I, P>& Pb,
                                                       int splits = 1) {
  constexpr int M = Fam::M, N = Fam::N;
  ParametricPreparation<I, M, P> r;
  r.Pb = Pb;
  std::array<double, N> w0;
  for (int i = 0; i < M; ++i) w0[i] = u0[i];
  for (int j = 0; j < P; ++j) w0[M + j] = p0[j];
  Eigen::Matrix<double, M, 1> f0;
  Eigen::Matrix<double, M, N> J0;
  evaluate_with_jacobian(fam, w0, f0, J0);
  const Eigen::Matrix<double, M, M> J0u = J0.template leftCols<M>();
  const auto Y = approximate_inverse<M>(J0u);
  if (!Y) return r;
  r.Y = *Y;

  Box<I, P> h;
  for (int j = 0; j < P; ++j) h[j] = Pb[j] - I(p0[j]);
  const Box<I, M> c = chord<I, M, P>(u0, G, H, h);
  // The chord's derivative in the family's unknowns over Pb: column j is (dc/dp_j, e_j).
  auto slope = [&](int i, int j) { return i < M ? chord_slope<I, M, P>(G, H, h, i, j) : I(i - M == j ? 1.0 : 0.0); };

  // Phi: phi(p) = F(c(p), p) over each of the splits^P sub-boxes S of Pb by its second-order Taylor
  // form around the sub-box's centre s, phi(s) + phi'(s) (S - s) + (S - s)^T phi''(S) (S - s) / 2
  // (nested duals along the chord's directions). The chord follows the zero set to second order, so
  // phi is of third order in h, and the width of the interval phi''(S), the part that the
  // evaluation's dependency inflates, shrinks with S.
  {
    using D1 = Dual<I, P>;
    using D2 = Dual<D1, P>;
    const int subs = [&] {
      int k = 1;
      for (int j = 0; j < P; ++j) k *= splits;
      return k;
    }();
    for (int sidx = 0; sidx < subs; ++sidx) {
      Box<I, P> hs, hm;  // the sub-box and its centre, relative to p0
      for (int j = 0, rest = sidx; j < P; ++j, rest /= splits) {
        const int a = rest % splits;
        const double lo = Pb[j].lo(), hi = Pb[j].hi();
        const double x0 = a == 0 ? lo : lo + (hi - lo) * (double(a) / splits);
        const double x1 = a + 1 == splits ? hi : lo + (hi - lo) * (double(a + 1) / splits);
        const double xm = 0.5 * x0 + 0.5 * x1;
        hs[j] = I(x0, x1) - I(p0[j]);
        hm[j] = I(xm) - I(p0[j]);
      }
      const Box<I, M> cs = chord<I, M, P>(u0, G, H, hs), cm = chord<I, M, P>(u0, G, H, hm);
      std::array<D1, N> xm;
      std::array<D2, N> x2;
      for (int i = 0; i < N; ++i) {
        const bool par = i >= M;
        xm[i] = D1(par ? hm[i - M] + I(p0[i - M]) : cm[i]);
        D1 inner(par ? hs[i - M] + I(p0[i - M]) : cs[i]);
        for (int j = 0; j < P; ++j) {
          xm[i].v[j] = par ? I(i - M == j ? 1.0 : 0.0) : chord_slope<I, M, P>(G, H, hm, i, j);
          inner.v[j] = par ? I(i - M == j ? 1.0 : 0.0) : chord_slope<I, M, P>(G, H, hs, i, j);
        }
        x2[i] = D2(inner);
        for (int j = 0; j < P; ++j) {
          x2[i].v[j] = D1(inner.v[j]);
          if (!par)
            for (int k = 0; k < P; ++k) x2[i].v[j].v[k] = I(H[i][sym_index<P>(j, k)]);
        }
      }
      std::array<D1, M> fm;
      fam(xm, fm);
      std::array<D2, M> f2;
      fam(x2, f2);
      Box<I, M> Phi;
      for (int i = 0; i < M; ++i) {
        I s = fm[i].a;
        for (int j = 0; j < P; ++j) {
          const I dj = hs[j] - hm[j];
          s += fm[i].v[j] * dj;
          s += f2[i].v[j].v[j] * sqr(dj) * I(0.5);
          for (int k = j + 1; k < P; ++k) s += f2[i].v[j].v[k] * (dj * (hs[k] - hm[k]));
        }
        Phi[i] = s;
      }
      if (!bounded(Phi)) {
        r.outcome = ParametricOutcome::not_evaluable;
        return r;
      }
      const Box<I, M> YPhi = times(*Y, Phi);
      for (int i = 0; i < M; ++i) r.yphi[i] = std::max(r.yphi[i], static_cast<double>(mag(YPhi[i])));
    }
  }

  // J_u along the chord, Jc = J_u(u0, p0) + sum_j (d/dp_j J_u(c(p), p))(Pb) h_j (mean value form in
  // p, the derivative by a dual along the chord's direction j over the Jacobian's duals), and off the
  // chord, for w in c(p) + [-R, R], |(J_u(w) - J_u(c(p), p)) v| <= E |v| with E R = the family's
  // hessian_row_bounds over U with weights R. So for every Jacobian A between two points of the box
  // |I - Y A| <= |I - Y Jc| + |Y| E, and b = |Y Phi| + |I - Y Jc| R + |Y| E R < R makes the spectral
  // radius of that bound < 1 (Perron): existence and uniqueness in every box X_p.
  IMat<I, M, M> Jc;
  {
    using Di = Dual<I, N>;
    using Do = Dual<Di, P>;
    std::array<Di, N> xp;
    std::array<Do, N> xo;
    for (int i = 0; i < N; ++i) {
      xp[i] = Di::variable(I(w0[i]), i);
      Di inner = Di::variable(i < M ? c[i] : Pb[i - M], i);
      xo[i] = Do(inner);
      for (int j = 0; j < P; ++j) xo[i].v[j] = Di(slope(i, j));
    }
    std::array<Di, M> fp;
    fam(xp, fp);
    std::array<Do, M> fo;
    fam(xo, fo);
    for (int i = 0; i < M; ++i)
      for (int k = 0; k < M; ++k) {
        I s = fp[i].v[k];
        for (int j = 0; j < P; ++j) s += fo[i].v[j].v[k] * h[j];
        Jc[i][k] = s;
      }
    for (const auto& row : Jc)
      if (!bounded(row)) {
        r.outcome = ParametricOutcome::not_evaluable;
        return r;
      }
  }
  r.C = identity_minus(*Y, Jc);
  r.c = c;
  r.outcome = ParametricOutcome::certified;
  return r;
}

// The test for one R, after parametric_prepare (outcome certified).
template <class I, System Fam, int P>
  requires(Fam::N == Fam::M + P)
ParametricCertificate<I, Fam::M, P> parametric_test(const Fam& fam, const ParametricPreparation<I, Fam::M, P>& prep,
                                                    const std::array<double, Fam::M>& R) {
  constexpr int M = Fam::M, N = Fam::N;
  ParametricCertificate<I, M, P> r;
  r.outcome = prep.outcome;
  if (prep.outcome != ParametricOutcome::certified) return r;
  r.Y = prep.Y;
  r.yphi = prep.yphi;
  const Box<I, M>& c = prep.c;
  const Box<I, P>& Pb = prep.Pb;
  Box<I, N> W;
  for (int i = 0; i < M; ++i) W[i] = c[i] + I(-R[i], R[i]);
  for (int j = 0; j < P; ++j) W[M + j] = Pb[j];
  std::array<double, N> d{};
  for (int i = 0; i < M; ++i) d[i] = R[i];
  std::array<double, M> ER;
  fam.hessian_row_bounds(W, d, ER);
  for (double e : ER)
    if (!std::isfinite(e)) {
      r.outcome = ParametricOutcome::not_evaluable;
      return r;
    }

  const IMat<I, M, M>& C = prep.C;
  bool contracts = true;
  for (int i = 0; i < M; ++i) {
    I s = I(-r.yphi[i], r.yphi[i]);
    for (int k = 0; k < M; ++k) {
      r.Cmag(i, k) = static_cast<double>(mag(C[i][k]));
      s += C[i][k] * I(-R[k], R[k]);
      s += I(std::fabs(prep.Y(i, k))) * I(-ER[k], ER[k]);
    }
    r.b[i] = static_cast<double>(mag(s));
    if (!(r.b[i] < R[i])) contracts = false;
  }
  if (!contracts) {
    r.outcome = ParametricOutcome::no_contraction;
    return r;
  }
  for (int i = 0; i < M; ++i) r.enclosure[i] = c[i] + I(-r.b[i], r.b[i]);
  r.outcome = ParametricOutcome::certified;
  return r;
}

template <class I, System Fam, int P>
  requires(Fam::N == Fam::M + P)
ParametricCertificate<I, Fam::M, P> parametric_krawczyk(const Fam& fam, const std::array<double, Fam::M>& u0,
                                                        const std::array<std::array<double, P>, Fam::M>& G,
                                                        const Curvature<Fam::M, P>& H,
                                                        const std::array<double, P>& p0, const Box<I, P>& Pb,
                                                        const std::array<double, Fam::M>& R, int splits = 1) {
  return parametric_test(fam, parametric_prepare<I, Fam, P>(fam, u0, G, H, p0, Pb, splits), R);
}

}  // namespace catena
