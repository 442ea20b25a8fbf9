// Certified enumeration of the IK solutions of a 6-cable robot (see ik_enumeration.hpp).
#include "catena/robots/ik_enumeration.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <atomic>
#include <mutex>
#include <stdexcept>

#include "catena/robots/systems.hpp"
#include "catena/solvers/branch_and_prune.hpp"
#include "catena/solvers/krawczyk.hpp"
#include "catena/solvers/newton.hpp"

namespace catena {

namespace {

using I = Interval;
using F2 = std::array<I, 2>;
constexpr int kCables = 6;

// ---- one cable ---------------------------------------------------------------------------------
// g(Fx, Fz, L0) = B(Fx, Fz, L0) - (d, h): cable i's two IK residuals at the pose.
struct CableEquations {
  const CdprModel* model = nullptr;
  int i = 0;
  I d, h;            // enclosures of the horizontal distance and the height A_i -> B_i
  double dd = 0.0, hd = 0.0;

  template <class T>
  std::array<T, 2> operator()(const T& Fx, const T& Fz, const T& L0) const {
    const CableEnd<T> e = model->cable_end(i, Fx, Fz, L0);
    if constexpr (std::is_constructible_v<T, Interval>)
      return {e.x - d, e.z - h};
    else
      return {e.x - dd, e.z - hd};
  }
};

// For fixed L0: the 2 x 2 system in (Fx, Fz), with L0 a constant of scalar type P.
template <class P>
struct CableAtLength {
  static constexpr int M = 2, N = 2;
  const CableEquations* cable;
  P L0;
  template <class T>
  void operator()(const std::array<T, 2>& x, std::array<T, 2>& f) const {
    f = (*cable)(x[0], x[1], T(L0));
  }
};

// Floating-point Newton at fixed L0, damped, keeping Fx > 0.
bool solve_cable(const CableEquations& c, double L0, std::array<double, 2>& F) {
  const CableAtLength<double> sys{&c, L0};
  for (int it = 0; it < 60; ++it) {
    Eigen::Vector2d f;
    Eigen::Matrix2d J;
    evaluate_with_jacobian(sys, F, f, J);
    const double r = f.lpNorm<Eigen::Infinity>();
    if (!std::isfinite(r)) return false;
    const double det = J.determinant();
    if (!std::isfinite(det) || det == 0.0) return false;
    const Eigen::Vector2d dx = J.inverse() * f;
    double t = 1.0;
    std::array<double, 2> Fn{};
    for (int half = 0; half < 40; ++half, t *= 0.5) {
      Fn = {F[0] - t * dx(0), F[1] - t * dx(1)};
      if (Fn[0] <= 0.0) continue;
      double rn = 0.0;
      for (double v : evaluate(sys, Fn)) rn = std::max(rn, std::fabs(v));
      if (std::isfinite(rn) && (rn < r || r < 1e-12)) break;
    }
    const double step = std::max(std::fabs(F[0] - Fn[0]), std::fabs(F[1] - Fn[1]));
    F = Fn;
    if (step <= 1e-14 * (1.0 + std::fabs(F[0]) + std::fabs(F[1]))) return true;
    if (it > 3 && r < 1e-13) return true;
  }
  double r = 0.0;
  for (double v : evaluate(sys, F)) r = std::max(r, std::fabs(v));
  return r < 1e-9;
}

// The parametric Krawczyk image of the force box X for L0 in the interval L.
F2 cable_krawczyk(const CableEquations& c, const F2& X, const I& L, bool& inside) {
  const std::array<double, 2> xm = midpoint(X);
  Eigen::Vector2d f0;
  Eigen::Matrix2d J0;
  evaluate_with_jacobian(CableAtLength<double>{&c, mid(L)}, xm, f0, J0);
  inside = false;
  const double det = J0.determinant();
  if (!std::isfinite(det) || det == 0.0) return X;
  const Eigen::Matrix2d Y = J0.inverse();
  const CableAtLength<I> sys{&c, L};
  const F2 xt{I(xm[0]), I(xm[1])};
  const F2 ft = enclose(sys, xt);
  F2 fX;
  IMat<I, 2, 2> JX;
  enclose_with_jacobian(sys, X, fX, JX);
  bool ok = true;
  double contraction = 0.0;
  const F2 K = detail::root_operator<I, 2>(RootTestMethod::Krawczyk, Y, xt, ft, JX, X, false, ok,
                                           contraction);
  inside = ok && bounded(K) && interior(K[0], X[0]) && interior(K[1], X[1]);
  return K;
}

// A piece of cable i's curve: for every L0 in L there is exactly one force in F (Fx > 0) that
// joins A_i to B_i, and no other force with Fx > 0.
struct Piece {
  I L;
  F2 F;
  bool admissible = true;  // false: no force of F with L0 in L satisfies the limits
};

// The curve over a sub-interval l of a piece: Krawczyk images intersected (every zero of the box
// lies in its image), so the enclosure shrinks with l.
F2 enclose_on(const CableEquations& c, const Piece& p, const I& l) {
  F2 X = p.F;
  for (int it = 0; it < 3; ++it) {
    bool inside = false;
    const F2 K = cable_krawczyk(c, X, l, inside);
    if (!bounded(K)) break;
    const F2 Xn{intersect(X[0], K[0]), intersect(X[1], K[1])};
    if (Xn[0].is_empty() || Xn[1].is_empty()) return Xn;  // cannot happen for a valid piece
    const bool small = width(Xn[0]) > 0.5 * width(X[0]) && width(Xn[1]) > 0.5 * width(X[1]);
    X = Xn;
    if (small) break;
  }
  return X;
}

// dF/dL0 = -J_F^-1 dg/dL0 over (X, L).
F2 curve_slope(const CableEquations& c, const F2& X, const I& L) {
  using D = Dual<I, 3>;
  const auto g = c(D::variable(X[0], 0), D::variable(X[1], 1), D::variable(L, 2));
  const I a = g[0].v[0], b = g[0].v[1], cc = g[1].v[0], dd = g[1].v[1];
  const I gx = g[0].v[2], gz = g[1].v[2];
  const I det = a * dd - b * cc;
  return {-(dd * gx - b * gz) / det, -(a * gz - cc * gx) / det};
}

// Below this length no force with |Fx|, |Fz| <= T stretches the cable to the chord:
// |B - A| <= int (1 + T(s)/EA0) ds <= L0 (1 + sqrt(T^2 + (T + w L0)^2)/EA0).
double shortest_length(const CableEquations& c, double T) {
  const double EA0 = c.model->cable[c.i].EA0, w = c.model->cable[c.i].w;
  const double chord = sqrt(sqr(c.d) + sqr(c.h)).lo();
  auto reach_hi = [&](double L) {
    const I Li(L);
    return (Li * (1.0 + sqrt(sqr(I(T)) + sqr(I(T) + w * Li)) / EA0)).hi();
  };
  double lo = 0.0, hi = chord;
  for (int it = 0; it < 100; ++it) {
    const double m = 0.5 * (lo + hi);
    (reach_hi(m) < chord ? lo : hi) = m;
  }
  return lo;  // reach_hi(lo) < chord: every L0 <= lo is excluded
}

// Traces cable c's curve over [L_lo, L_max] into certified pieces. Throws if it cannot.
std::vector<Piece> trace_curve(const CableEquations& c, double L_lo, double L_max) {
  std::vector<Piece> pieces;
  const double EA0 = c.model->cable[c.i].EA0, w = c.model->cable[c.i].w;
  const double chord = std::hypot(c.dd, c.hd);
  // A taut start: the straight elastic cable, with half its weight carried at B.
  double La = std::max(L_lo, 1e-3);
  const double tau = std::max(EA0 * (chord / La - 1.0), 10.0 * w * chord);
  std::array<double, 2> Fa{tau * c.dd / chord, tau * c.hd / chord + 0.5 * w * La};
  if (!solve_cable(c, La, Fa)) throw std::runtime_error("IK enumeration: cable curve start failed");
  double step = 0.01 * La;
  while (La < L_max) {
    const double Lb = std::min(L_max, La + step);
    std::array<double, 2> Fb = Fa;
    bool done = false;
    if (solve_cable(c, Lb, Fb) && Fb[0] > 0.0) {
      F2 X;
      for (int k = 0; k < 2; ++k) {
        const double wk = std::fabs(Fb[k] - Fa[k]);
        const double pad = 0.1 * wk + 1e-9 * (std::fabs(Fa[k]) + std::fabs(Fb[k])) + 1e-12;
        X[k] = I(std::min(Fa[k], Fb[k]) - pad, std::max(Fa[k], Fb[k]) + pad);
      }
      const I L(La, Lb);
      bool inside = false;
      const F2 K = cable_krawczyk(c, X, L, inside);
      if (inside && K[0].lo() > 0.0) {
        pieces.push_back({L, K});
        La = Lb;
        Fa = Fb;
        step = std::min(step * 1.6, 0.2 * La);
        done = true;
      }
    }
    static const bool dbg = std::getenv("CATENA_ENUM_DEBUG") != nullptr;
    if (dbg) std::fprintf(stderr, "trace L %.6f step %.3g F %.4f %.4f done %d\n", La, step, Fa[0], Fa[1], int(done));
    if (!done) {
      step *= 0.5;
      if (step < 1e-10 * La) throw std::runtime_error("IK enumeration: cable curve tracing stalled");
    }
  }
  return pieces;
}

// Can a force in F with L0 in L be admissible? False only when certainly not.
bool may_be_admissible(const F2& F, const I& L, double T, double L_min, double L_max) {
  if (F[0].is_empty() || F[1].is_empty()) return false;
  if (F[0].hi() <= 0.0 || F[0].lo() > T) return false;
  if (F[1].lo() > T || F[1].hi() < -T) return false;
  if ((sqr(F[0]) + sqr(F[1])).lo() > (sqr(I(T))).hi()) return false;
  return !(L.hi() < L_min || L.lo() > L_max);
}

// ---- the search in the six lengths ------------------------------------------------------------
using LBox = std::array<I, kCables>;

struct Enumerator {
  const CdprModel& model;
  Eigen::Vector3d C;
  double T;
  IkEnumerationOptions opt;
  std::array<CableEquations, kCables> cable;
  std::array<std::vector<Piece>, kCables> pieces;  // the whole curve [L_lo, L_max], by increasing L0
  // Equilibrium G = c + sum_i (Wx_i Fx_i + Wz_i Fz_i) (the model's scaled rows 12..17).
  std::array<I, 6> c0;
  std::array<std::array<I, kCables>, 6> Wx, Wz;
  IkSystem<6> ik;

  mutable std::mutex out_mutex;
  mutable std::vector<CertifiedIk> solutions;
  mutable std::vector<UndecidedIk> undecided;
  mutable std::atomic<int> candidates{0};

  Enumerator(const CdprModel& m, const Eigen::Vector3d& c, double t, const IkEnumerationOptions& o)
      : model(m), C(c), T(t), opt(o), ik(m, c) {
    for (int i = 0; i < kCables; ++i) {
      const auto gi = m.geometry(i, I(C.x()), I(C.y()), I(C.z()));
      const auto gd = m.geometry(i, C.x(), C.y(), C.z());
      cable[i] = {&m, i, gi.d, gi.h, gd.d, gd.h};
    }
    // The equilibrium rows are linear in the forces: their Jacobian is W, their value at zero
    // forces is c0 (the L0 entries are irrelevant to them).
    using D = Dual<I, 18>;
    std::array<D, 18> q;
    for (int k = 0; k < 18; ++k) q[k] = D::variable(I(k % 3 == 2 ? 1.0 : 0.0), k);
    std::array<D, 18> f;
    m.ik_residuals(q.data(), D(I(C.x())), D(I(C.y())), D(I(C.z())), f.data());
    for (int e = 0; e < 6; ++e) {
      c0[e] = f[12 + e].a;
      for (int i = 0; i < kCables; ++i) {
        Wx[e][i] = f[12 + e].v[3 * i];
        Wz[e][i] = f[12 + e].v[3 * i + 1];
      }
    }
  }

  // Force enclosures of every cable over the lengths L; contracts L to the pieces met.
  // Per cable, `parts` receives the (clipped length, force) of each piece met.
  struct Part {
    I L;
    F2 F;
  };
  bool enclose_forces(LBox& L, std::array<F2, kCables>& F,
                      std::array<std::vector<Part>, kCables>& parts, bool refine) const {
    for (int i = 0; i < kCables; ++i) {
      parts[i].clear();
      const auto& ps = pieces[i];
      auto it = std::lower_bound(ps.begin(), ps.end(), L[i].lo(),
                                 [](const Piece& p, double v) { return p.L.hi() < v; });
      int met = 0;
      for (auto jt = it; jt != ps.end() && jt->L.lo() <= L[i].hi(); ++jt) ++met;
      for (; it != ps.end() && it->L.lo() <= L[i].hi(); ++it) {
        const I l = intersect(it->L, L[i]);
        if (l.is_empty() || !it->admissible) continue;
        F2 Fp = (refine && met <= 3) ? enclose_on(cable[i], *it, l) : it->F;
        Fp[0] = intersect(Fp[0], I(0.0, T));
        Fp[1] = intersect(Fp[1], I(-T, T));
        if (!may_be_admissible(Fp, l, T, opt.L_min, opt.L_max)) continue;
        parts[i].push_back({l, Fp});
      }
      if (parts[i].empty()) return false;
      I Lh = parts[i].front().L;
      F2 Fh = parts[i].front().F;
      for (const Part& p : parts[i]) {
        Lh = hull(Lh, p.L);
        Fh = {hull(Fh[0], p.F[0]), hull(Fh[1], p.F[1])};
      }
      L[i] = Lh;
      F[i] = Fh;
    }
    return true;
  }

  // Linear forward-backward on c0 + W F = 0; then drop the pieces whose forces left F.
  bool contract_equilibrium(LBox& L, std::array<F2, kCables>& F,
                            std::array<std::vector<Part>, kCables>& parts) const {
    for (int e = 0; e < 6; ++e) {
      std::array<I, 2 * kCables> term;
      for (int i = 0; i < kCables; ++i) {
        term[2 * i] = Wx[e][i] * F[i][0];
        term[2 * i + 1] = Wz[e][i] * F[i][1];
      }
      I sum = c0[e];
      for (const I& t : term) sum += t;
      if (!contains(sum, 0.0)) return false;
      for (int v = 0; v < 2 * kCables; ++v) {
        const I& coef = (v % 2 == 0) ? Wx[e][v / 2] : Wz[e][v / 2];
        if (contains(coef, 0.0)) continue;
        I rest = c0[e];
        for (int u = 0; u < 2 * kCables; ++u)
          if (u != v) rest += term[u];
        I& Fv = F[v / 2][v % 2];
        Fv = intersect(Fv, -rest / coef);
        if (Fv.is_empty()) return false;
        term[v] = coef * Fv;
      }
    }
    for (int i = 0; i < kCables; ++i) {
      auto& ps = parts[i];
      std::erase_if(ps, [&](const Part& p) {
        return intersect(p.F[0], F[i][0]).is_empty() || intersect(p.F[1], F[i][1]).is_empty();
      });
      if (ps.empty()) return false;
      I Lh = ps.front().L;
      for (const Part& p : ps) Lh = hull(Lh, p.L);
      L[i] = intersect(L[i], Lh);
    }
    return true;
  }

  // The piece of cable i that holds the length l (a point).
  const Piece* piece_at(int i, double l) const {
    const auto& ps = pieces[i];
    auto it = std::lower_bound(ps.begin(), ps.end(), l, [](const Piece& p, double v) { return p.L.hi() < v; });
    if (it == ps.end() || !contains(it->L, l)) return nullptr;
    return &*it;
  }

  // An enclosure of cable i's curve over the lengths l (every piece, admissible or not: the mean
  // value argument of the interval Newton runs along segments that may cross inadmissible parts).
  F2 curve_hull(int i, const I& l) const {
    const auto& ps = pieces[i];
    auto it = std::lower_bound(ps.begin(), ps.end(), l.lo(), [](const Piece& p, double v) { return p.L.hi() < v; });
    int met = 0;
    for (auto jt = it; jt != ps.end() && jt->L.lo() <= l.hi(); ++jt) ++met;
    F2 Fh{I::empty(), I::empty()};
    for (; it != ps.end() && it->L.lo() <= l.hi(); ++it) {
      const I li = intersect(it->L, l);
      if (li.is_empty()) continue;
      const F2 Fp = met <= 3 ? enclose_on(cable[i], *it, li) : it->F;
      Fh = {hull(Fh[0], Fp[0]), hull(Fh[1], Fp[1])};
    }
    return Fh;
  }

  // 6 x 6 interval Newton (Hansen-Sengupta) on G(L) = c0 + W F(L).
  BoxTest newton_lengths(LBox& L, std::array<std::array<double, 2>, kCables>& Fmid) const {
    std::array<F2, kCables> F;
    for (int i = 0; i < kCables; ++i) {
      F[i] = curve_hull(i, L[i]);
      if (!bounded(F[i])) return BoxTest::Failed;
    }
    std::array<double, kCables> Lm;
    LBox Lt;
    std::array<F2, kCables> Fpt;
    for (int i = 0; i < kCables; ++i) {
      Lm[i] = mid(L[i]);
      const Piece* p = piece_at(i, Lm[i]);
      if (!p) return BoxTest::Failed;
      Lt[i] = I(Lm[i]);
      Fpt[i] = enclose_on(cable[i], *p, Lt[i]);
      Fmid[i] = {mid(Fpt[i][0]), mid(Fpt[i][1])};
    }
    std::array<I, 6> ft;
    IMat<I, 6, 6> JG;
    std::array<F2, kCables> slope;
    for (int i = 0; i < kCables; ++i) slope[i] = curve_slope(cable[i], F[i], L[i]);
    for (int e = 0; e < 6; ++e) {
      I s = c0[e];
      for (int i = 0; i < kCables; ++i) {
        s += Wx[e][i] * Fpt[i][0] + Wz[e][i] * Fpt[i][1];
        JG[e][i] = Wx[e][i] * slope[i][0] + Wz[e][i] * slope[i][1];
      }
      ft[e] = s;
    }
    if (!bounded(ft)) return BoxTest::Failed;
    for (const auto& row : JG)
      if (!bounded(row)) return BoxTest::Failed;
    const auto Y = approximate_inverse<6>(mid_matrix(JG));
    if (!Y) return BoxTest::Failed;
    bool ok = true;
    double contraction = 0.0;
    const LBox K = detail::root_operator<I, 6>(RootTestMethod::HansenSengupta, *Y, Lt, ft, JG, L,
                                               true, ok, contraction);
    bool inside = ok;
    LBox out = L;
    for (int i = 0; i < kCables; ++i) {
      if (!bounded(std::array<I, 1>{K[i]})) {
        inside = false;
        continue;
      }
      out[i] = intersect(K[i], L[i]);
      if (out[i].is_empty()) return BoxTest::NoSolution;
      inside = inside && interior(K[i], L[i]);
    }
    L = out;
    return inside ? BoxTest::Unique : BoxTest::Contracted;
  }

  // A box of lengths proved to hold exactly one solution: certify it on the 18 x 18 system.
  void certify(const LBox& L, const std::array<std::array<double, 2>, kCables>& Fmid) const {
    ++candidates;
    std::array<double, 18> q;
    for (int i = 0; i < kCables; ++i) {
      q[3 * i] = Fmid[i][0];
      q[3 * i + 1] = Fmid[i][1];
      q[3 * i + 2] = mid(L[i]);
    }
    newton(ik, q);
    const auto cert = verify_root<I>(ik, q);
    std::array<I, 18> box = cert.enclosure;
    std::string reason;
    if (!cert.certified()) {
      reason = std::string("18x18 Krawczyk: ") + to_string(cert.status);
    } else {
      for (int i = 0; i < kCables && reason.empty(); ++i)
        if (!subset(box[3 * i + 2], L[i])) reason = "certified solution outside its box of lengths";
    }
    if (!reason.empty()) {
      // Nothing proved about the 18 x 18 solution: report the box of lengths.
      std::array<I, 18> b;
      std::array<F2, kCables> F;
      std::array<std::vector<Part>, kCables> parts;
      LBox Lc = L;
      if (enclose_forces(Lc, F, parts, true))
        for (int i = 0; i < kCables; ++i) b[3 * i] = F[i][0], b[3 * i + 1] = F[i][1], b[3 * i + 2] = L[i];
      std::lock_guard<std::mutex> lock(out_mutex);
      undecided.push_back({b, reason});
      return;
    }
    // Admissibility of the one solution in `box`.
    bool sure = true, impossible = false;
    const I T2 = sqr(I(T));
    for (int i = 0; i < kCables; ++i) {
      const I& Fx = box[3 * i];
      const I& Fz = box[3 * i + 1];
      const I& L0 = box[3 * i + 2];
      const I H = sqr(Fx) + sqr(Fz);
      if (Fx.hi() <= 0.0 || Fx.lo() > T || H.lo() > T2.hi() || L0.hi() < opt.L_min || L0.lo() > opt.L_max)
        impossible = true;
      if (!(Fx.lo() > 0.0 && Fx.hi() <= T && H.hi() <= T2.lo() && Fz.lo() >= -T && Fz.hi() <= T &&
            L0.lo() >= opt.L_min && L0.hi() <= opt.L_max))
        sure = false;
    }
    if (impossible) return;
    std::lock_guard<std::mutex> lock(out_mutex);
    if (sure)
      solutions.push_back({box, q, max_width(box)});
    else
      undecided.push_back({box, "one certified solution on an admissibility limit"});
  }

  Prune prune(LBox& L) const {
    std::array<F2, kCables> F;
    std::array<std::vector<Part>, kCables> parts;
    for (int round = 0; round < 6; ++round) {
      const auto w0 = widths(L);
      if (!enclose_forces(L, F, parts, true)) return Prune::Empty;
      if (!contract_equilibrium(L, F, parts)) return Prune::Empty;
      bool few = true;
      for (int i = 0; i < kCables; ++i) few = few && parts[i].size() <= 3;
      if (few) {
        std::array<std::array<double, 2>, kCables> Fmid;
        const LBox before = L;
        const BoxTest t = newton_lengths(L, Fmid);
        if (t == BoxTest::NoSolution) return Prune::Empty;
        if (t == BoxTest::Unique) {
          certify(before, Fmid);
          return Prune::Unique;
        }
      }
      if (relative_size(L, w0) > 0.8 * kCables) break;
    }
    return Prune::Open;
  }

  // Bisect the cable whose force enclosure is widest (its lengths contribute most uncertainty).
  int split(const LBox& L) const {
    std::array<F2, kCables> F;
    std::array<std::vector<Part>, kCables> parts;
    LBox Lc = L;
    const bool ok = enclose_forces(Lc, F, parts, false);
    int best = -1;
    double s_best = -1.0;
    for (int i = 0; i < kCables; ++i) {
      if (width(L[i]) <= opt.min_width * (1.0 + std::fabs(mid(L[i])))) continue;
      const double s = ok ? width(F[i][0]) + width(F[i][1]) : width(L[i]);
      if (s > s_best) {
        s_best = s;
        best = i;
      }
    }
    return best;
  }
};

}  // namespace

IkEnumeration enumerate_ik(const CdprModel& model, const Eigen::Vector3d& C, double T,
                           const IkEnumerationOptions& opt) {
  if (model.n() != kCables) throw std::invalid_argument("enumerate_ik: the robot must have 6 cables");
  for (const auto& c : model.cable)
    if (c.ideal || !(c.w > 0.0) || !(c.EA0 > 0.0))
      throw std::invalid_argument("enumerate_ik: every cable must be elastic and heavy");
  if (!(T > 0.0) || !(opt.L_max > opt.L_min)) throw std::invalid_argument("enumerate_ik: bad limits");
  const auto t0 = std::chrono::steady_clock::now();
  IkEnumeration out;
  Enumerator en(model, C, T, opt);

  LBox L0;
  for (int i = 0; i < kCables; ++i) {
    const double L_lo = std::max(opt.L_min, shortest_length(en.cable[i], T));
    if (L_lo >= opt.L_max) return out;  // cable i cannot reach B_i within the limits
    en.pieces[i] = trace_curve(en.cable[i], L_lo, opt.L_max);
    out.stats.pieces += long(en.pieces[i].size());
    if (std::getenv("CATENA_ENUM_DEBUG")) {
      int adm = 0;
      for (const Piece& p : en.pieces[i]) adm += may_be_admissible(p.F, p.L, T, opt.L_min, opt.L_max);
      std::fprintf(stderr, "cable %d: L_lo %.4f, %zu pieces, %d admissible\n", i, L_lo, en.pieces[i].size(), adm);
      for (const Piece& p : en.pieces[i])
        if (may_be_admissible(p.F, p.L, T, opt.L_min, opt.L_max))
          std::fprintf(stderr, "   [%.4f %.4f] Fx [%.2f %.2f] Fz [%.2f %.2f]\n", p.L.lo(), p.L.hi(),
                       p.F[0].lo(), p.F[0].hi(), p.F[1].lo(), p.F[1].hi());
    }
    L0[i] = I::empty();
    for (Piece& p : en.pieces[i]) {
      p.admissible = may_be_admissible(p.F, p.L, T, opt.L_min, opt.L_max);
      if (p.admissible) L0[i] = hull(L0[i], p.L);
    }
    if (L0[i].is_empty()) {
      out.stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      return out;
    }
  }
  out.stats.seconds_curves = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  BranchAndPruneOptions bp;
  bp.threads = opt.threads;
  bp.max_boxes = opt.max_boxes;
  const auto res = branch_and_prune(
      L0, [&](LBox& L) { return en.prune(L); }, [&](const LBox& L) { return en.split(L); }, bp);
  out.stats.boxes = res.boxes;
  out.stats.truncated = res.truncated;
  out.stats.candidates = en.candidates;
  out.solutions = std::move(en.solutions);
  out.undecided = std::move(en.undecided);
  for (const LBox& L : res.undecided) {
    LBox Lc = L;
    std::array<F2, kCables> F;
    std::array<std::vector<Enumerator::Part>, kCables> parts;
    std::array<I, 18> b;
    const bool ok = en.enclose_forces(Lc, F, parts, true);
    for (int i = 0; i < kCables; ++i) {
      b[3 * i] = ok ? F[i][0] : I(0.0, T);
      b[3 * i + 1] = ok ? F[i][1] : I(-T, T);
      b[3 * i + 2] = L[i];
    }
    out.undecided.push_back({b, res.truncated ? "search truncated" : "minimal width reached"});
  }
  std::sort(out.solutions.begin(), out.solutions.end(),
            [](const CertifiedIk& a, const CertifiedIk& b) { return box_less(a.box, b.box); });
  std::sort(out.undecided.begin(), out.undecided.end(),
            [](const UndecidedIk& a, const UndecidedIk& b) { return box_less(a.box, b.box); });
  out.stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace catena
