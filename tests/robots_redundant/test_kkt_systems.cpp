// The KKT families of robots/kkt_systems.hpp (issue 7) on COGIRO (calibrated), against
// independent computations: the tension margin by Ipopt (its argmin and multipliers) at poses
// where 3, 2 and 1 cables are active, finite differences of the residuals, and interval / MPFR
// evaluations that must enclose the double ones.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "catena/interval/mpfr_interval.hpp"

namespace catena {  // what cable.hpp's piecewise functions need for MPFR (as verify/mpfr_support.hpp)
inline Interval value_range(const MpfrInterval& x) { return to_interval(x); }
inline MpfrInterval hull_of(const MpfrInterval& a, const MpfrInterval& b) { return hull(a, b); }
}  // namespace catena

#include "catena/interval/jacobian.hpp"
#include "catena/robots/kkt_systems.hpp"
#include "catena/robots/redundant.hpp"
#include "catena/robots/systems.hpp"
#include "catena/solvers/krawczyk.hpp"
#include "catena/solvers/newton.hpp"

namespace {

using namespace catena;

const CdprModel& cogiro() {
  static const CdprModel m(load_robot(std::string(CATENA_SOURCE_DIR "/robots/") + "cogiro-calibrated.json"));
  return m;
}

// The family of the cables active at the Ipopt min-max of pose (x, y), with T = the margin
// there: that pose is then on the border of level T, and the argmin is a point of the family.
template <int k>
struct AtMargin {
  TensionMargin tm;
  KktFamily<8, k> fam;
  std::array<double, KktFamily<8, k>::N> u{};
  double stationarity = 0.0;  // left by the least-squares multipliers
};

template <int k>
AtMargin<k> at_margin(double x, double y) {
  AtMargin<k> a;
  TensionMarginOptions o;
  o.active_tolerance = 1e-5;
  a.tm = tension_margin(cogiro(), Eigen::Vector3d(x, y, 2.0), o);
  EXPECT_TRUE(a.tm.ok) << a.tm.status;
  EXPECT_EQ(int(a.tm.active.size()), k) << "at (" << x << ", " << y << ")";
  a.fam.model = &cogiro();
  a.fam.z = 2.0;
  a.fam.scale = a.tm.margin;
  for (int j = 0; j < k && j < int(a.tm.active.size()); ++j) {
    a.fam.limits[j] = {LimitKind::tension_b, a.tm.active[j], a.tm.margin};
    a.fam.sign[j] = 1.0;
  }
  a.u = kkt_start(a.fam, a.tm.q.data(), x, y, &a.stationarity);
  return a;
}

template <class S>
double max_abs(const S& f) {
  double r = 0.0;
  for (double v : f) r = std::max(r, std::fabs(v));
  return r;
}

// Ipopt's multipliers of t_i^2 / (m g)^2 <= s are those of v_i = t_i^2 / T^2 - 1 <= s' (the same
// constraints scaled by one positive factor), so they must equal the family's lambdas.
template <int k>
void expect_ipopt_point(const AtMargin<k>& a, double tol) {
  const auto f = evaluate(a.fam, a.u);
  EXPECT_LE(max_abs(f), tol);
  EXPECT_LE(a.stationarity, tol);
  const auto lambda = kkt_lambdas<8, k>(a.u);
  double sum = 0.0;
  for (int j = 0; j < k; ++j) {
    EXPECT_NEAR(lambda[j], a.tm.multipliers[a.tm.active[j]], 1e-4) << "cable " << a.tm.active[j] + 1;
    EXPECT_GT(lambda[j], 0.0);
    sum += lambda[j];
  }
  EXPECT_NEAR(sum, 1.0, 1e-14);
}

TEST(KktFamily, ThreeCablesAtTheStartPoseIsTheArcSystemWithItsMultipliers) {
  const AtMargin<3> a = at_margin<3>(0.0, 0.0);  // cables 2, 7, 8 at 400.02 N
  expect_ipopt_point(a, 1e-7);
  // Square with x fixed: Newton stays there, and Krawczyk proves a zero with every lambda > 0.
  KktFixed<8, 3> sys{a.fam, 0, 0.0};
  std::array<double, KktFixed<8, 3>::N> w = sys.reduce(a.u);
  const NewtonResult nr = newton(sys, w);
  ASSERT_TRUE(nr.converged);
  EXPECT_LE(nr.residual, 1e-12);
  const auto c = verify_root<Interval>(sys, w);
  ASSERT_TRUE(c.certified()) << to_string(c.status);
  constexpr int lam = KktFamily<8, 3>::LAM - 1;  // x is not an unknown of the fixed system
  const Interval l2 = c.enclosure[lam], l3 = c.enclosure[lam + 1], l1 = Interval(1.0) - l2 - l3;
  EXPECT_GT(l1.lower(), 0.0);
  EXPECT_GT(l2.lower(), 0.0);
  EXPECT_GT(l3.lower(), 0.0);
  // Its first 25 unknowns (q, y) solve the arc system BorderSystem<8, 3> with y free.
  const BorderSystem<8, 3> arc(cogiro(), a.fam.limits, Eigen::Vector3d(0.0, 0.0, 2.0), 1);
  std::array<double, 25> z;
  for (int i = 0; i < 25; ++i) z[i] = w[i];
  EXPECT_LE(max_abs(evaluate(arc, z)), 1e-12);
}

TEST(KktFamily, TwoAndOneCablePiecesOfTheIssue) {
  // Issue 7: at (-4.51, 2.27) only cables 3 and 4 are active (multipliers 0.15 / 0.85), at
  // (-5.0, 2.27) only cable 3. With T the margin there, the argmin is a point of the 2- and
  // 1-cable families, a local minimum: the reduced Hessian is positive definite.
  const AtMargin<2> two = at_margin<2>(-4.51, 2.27);
  expect_ipopt_point(two, 1e-6);
  EXPECT_NEAR(two.tm.margin, 453.79, 0.01);
  EXPECT_GT(kkt_reduced_hessian_min(two.fam, two.u), 0.0);
  const AtMargin<1> one = at_margin<1>(-5.0, 2.27);
  expect_ipopt_point(one, 1e-6);
  EXPECT_GT(kkt_reduced_hessian_min(one.fam, one.u), 0.0);
  // The test can fail: with sign -1 (the stationary point of -H_3, a maximum there) the
  // multipliers mu change sign and so does the reduced Hessian.
  KktFamily<8, 1> neg = one.fam;
  neg.sign[0] = -1.0;
  auto u = kkt_start(neg, one.tm.q.data(), -5.0, 2.27);
  EXPECT_LT(kkt_reduced_hessian_min(neg, u), 0.0);
  // Newton on the square system (y fixed) from the least-squares start converges in place.
  KktFixed<8, 2> sys{two.fam, 1, 2.27};
  auto w = sys.reduce(two.u);
  ASSERT_TRUE(newton(sys, w).converged);
  constexpr int ix = KktFamily<8, 2>::X;
  EXPECT_NEAR(w[ix], -4.51, 1e-5);
  const auto c = verify_root<Interval>(sys, w);
  EXPECT_TRUE(c.certified()) << to_string(c.status);
}

TEST(KktFamily, EventSystemsAddOneEquation) {
  const AtMargin<2> two = at_margin<2>(-4.51, 2.27);
  KktEvent<8, 2> ev{two.fam, 1, {}, 1.0};
  const auto f = evaluate(ev, two.u);
  constexpr int last = KktEvent<8, 2>::M - 1;
  EXPECT_EQ(f[last], (kkt_lambdas<8, 2>(two.u)[1]));
  ev.zero = -1;
  ev.extra = {LimitKind::tension_b, 0, two.tm.margin};
  const auto g = evaluate(ev, two.u);
  EXPECT_NEAR(g[last], two.tm.tension[0] * two.tm.tension[0] / (two.tm.margin * two.tm.margin) - 1.0,
              1e-12);
}

// The Jacobian through Dual<double, N> (nested Dual<., 3> inside) against central differences.
TEST(KktFamily, DualJacobianAgreesWithFiniteDifferences) {
  const AtMargin<2> a = at_margin<2>(-4.51, 2.27);
  using F = KktFamily<8, 2>;
  Eigen::Matrix<double, F::M, 1> f;
  Eigen::Matrix<double, F::M, F::N> J;
  evaluate_with_jacobian(a.fam, a.u, f, J);
  for (int c = 0; c < F::N; ++c) {
    const double h = 1e-6 * std::max(std::fabs(a.u[c]), 1.0);
    auto up = a.u, dn = a.u;
    up[c] += h;
    dn[c] -= h;
    const auto fu = evaluate(a.fam, up), fd = evaluate(a.fam, dn);
    for (int r = 0; r < F::M; ++r) {
      const double fdiff = (fu[r] - fd[r]) / (2 * h);
      EXPECT_NEAR(J(r, c), fdiff, 1e-5 * std::max(1.0, std::fabs(fdiff))) << "row " << r << " col " << c;
    }
  }
}

// Interval and MPFR evaluations of the family and of its Jacobian at random point boxes and
// small boxes enclose the double values at points inside.
TEST(KktFamily, IntervalAndMpfrEvaluationsEncloseTheDoubleOnes) {
  const AtMargin<3> a = at_margin<3>(0.0, 0.0);
  using F = KktFamily<8, 3>;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u01(-1.0, 1.0);
  for (int trial = 0; trial < 4; ++trial) {
    std::array<double, F::N> c;
    std::array<Interval, F::N> X;
    for (int i = 0; i < F::N; ++i) {
      c[i] = a.u[i] + 1e-3 * u01(rng) * std::max(std::fabs(a.u[i]), 1.0);
      const double r = 1e-6 * std::max(std::fabs(c[i]), 1.0);
      X[i] = Interval(c[i] - r, c[i] + r);
    }
    Eigen::Matrix<Interval, F::M, 1> fI;
    Eigen::Matrix<Interval, F::M, F::N> JI;
    evaluate_with_jacobian(a.fam, X, fI, JI);
    for (int s = 0; s < 3; ++s) {
      std::array<double, F::N> p;
      for (int i = 0; i < F::N; ++i) p[i] = s == 0 ? c[i] : X[i].lower() + 0.5 * (1 + u01(rng)) * (X[i].upper() - X[i].lower());
      Eigen::Matrix<double, F::M, 1> f;
      Eigen::Matrix<double, F::M, F::N> J;
      evaluate_with_jacobian(a.fam, p, f, J);
      for (int r = 0; r < F::M; ++r) {
        EXPECT_TRUE(fI(r).lower() <= f(r) && f(r) <= fI(r).upper()) << "row " << r;
        for (int k = 0; k < F::N; ++k) EXPECT_TRUE(JI(r, k).lower() <= J(r, k) && J(r, k) <= JI(r, k).upper());
      }
    }
    // MPFR at the point c (113 bits): encloses the double value, and is narrow.
    MpfrInterval::PrecisionScope bits(113);
    std::array<MpfrInterval, F::N> P;
    for (int i = 0; i < F::N; ++i) P[i] = MpfrInterval(c[i]);
    const auto fm = evaluate(a.fam, P);
    const auto fd = evaluate(a.fam, c);
    for (int r = 0; r < F::M; ++r) {
      const double lo = fm[r].lo_down(), hi = fm[r].hi_up(), tol = 1e-12 * std::max(1.0, std::fabs(fd[r]));
      EXPECT_TRUE(lo <= fd[r] + tol && fd[r] - tol <= hi) << "row " << r;
      EXPECT_LE(hi - lo, 1e-15 * std::max(1.0, std::fabs(fd[r]))) << "row " << r;
    }
  }
}

}  // namespace
