// Robots with more than 6 cables (COGIRO, 8 cables): the tension margin against independent
// fixed-L0 Newton solves, inside / outside, the KKT multipliers (floating and certified), the
// ideal LP against a brute-force vertex enumeration, the certified particular IK (and its
// re-certification in MPFR).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "catena/interval/jacobian.hpp"
#include "catena/interval/mpfr_interval.hpp"
#include "catena/robots/ik.hpp"
#include "catena/robots/ideal.hpp"
#include "catena/robots/redundant.hpp"
#include "catena/robots/systems.hpp"
#include "catena/solvers/krawczyk.hpp"
#include "catena/solvers/newton.hpp"
#include "redundant_oracles.hpp"

namespace {

using namespace catena;

Robot robot(const char* name) { return load_robot(std::string(CATENA_SOURCE_DIR "/robots/") + name); }

const Eigen::Vector3d kStart(0.0, 0.0, 2.0);
constexpr double kT = 470.0;

double ik_residual(const CdprModel& m, const Eigen::Vector3d& C, const std::vector<double>& q) {
  std::vector<double> f(2 * m.n() + 6);
  m.ik_residuals(q.data(), C.x(), C.y(), C.z(), f.data());
  double r = 0.0;
  for (double v : f) r = std::max(r, std::fabs(v));
  return r;
}

double max_tension_b(const std::vector<double>& q) {
  double t = 0.0;
  for (std::size_t i = 0; i < q.size() / 3; ++i) t = std::max(t, std::hypot(q[3 * i], q[3 * i + 1]));
  return t;
}

bool pulls(const std::vector<double>& q) {
  for (std::size_t i = 0; i < q.size() / 3; ++i)
    if (!(q[3 * i] > 0.0 && q[3 * i + 2] > 0.0)) return false;
  return true;
}

bool other_layers(const CdprModel& m, int a, int b) { return (m.b[a].z() > 0.5) != (m.b[b].z() > 0.5); }

// Session-1 facts, measured again: with the calibrated b4 / b5 the margin at (0, 0, 2) is 400 N
// (cables 2, 7, 8 at the maximum); with Table II as printed it is 778 N, above T, with cables 4
// and 8 nearly slack.
TEST(TensionMargin, StartPoseOfCogiro) {
  const CdprModel cal(robot("cogiro-calibrated.json"));
  const TensionMargin a = tension_margin(cal, kStart);
  ASSERT_TRUE(a.ok) << a.status;
  EXPECT_NEAR(a.margin, 400.02, 0.01);
  EXPECT_EQ(a.active, (std::vector<int>{1, 6, 7}));
  EXPECT_LE(a.residual, 1e-9);
  double sum = 0.0;
  for (int i = 0; i < 8; ++i) {
    EXPECT_GE(a.multipliers[i], -1e-8);
    sum += a.multipliers[i];
  }
  EXPECT_NEAR(sum, 1.0, 1e-6);  // d/ds of the Lagrangian

  const CdprModel tab(robot("cogiro.json"));
  const TensionMargin b = tension_margin(tab, kStart);
  ASSERT_TRUE(b.ok) << b.status;
  EXPECT_NEAR(b.margin, 778.23, 0.01);
  EXPECT_GT(b.margin, kT);
  EXPECT_LT(b.tension[3], 30.0);  // cable 4
  // The exact bound at A is above the one at B (the cable's weight).
  TensionMarginOptions oa;
  oa.tension = LimitKind::tension_a;
  const TensionMargin c = tension_margin(cal, kStart, oa);
  ASSERT_TRUE(c.ok) << c.status;
  EXPECT_GT(c.margin, a.margin);
  EXPECT_LT(c.margin, a.margin + 0.064 * 9.81 * 12.0);  // at most w L0 more, L0 < 12 m here
}

// At random poses: the Ipopt point satisfies the IK to 1e-9, and no IK solution nearby (random
// fixed-L0 Newton solves, an independent square solver) has a smaller largest tension.
TEST(TensionMargin, NoNearbyIkSolutionHasASmallerLargestTension) {
  const CdprModel m(robot("cogiro-calibrated.json"));
  std::mt19937_64 rng(11);
  // L0 moves of a millimetre: EA0 / L0 is about 80 kN/m, so 1 mm changes a tension by ~80 N.
  std::uniform_real_distribution<double> ux(-3.0, 3.0), uy(-2.0, 2.0), dl(-1e-3, 1e-3);
  std::uniform_int_distribution<int> cable(0, 7);
  int poses = 0, solves = 0;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d C(ux(rng), uy(rng), 2.0);
    const TensionMargin t = tension_margin(m, C);
    ASSERT_TRUE(t.ok) << t.status << " at " << C.transpose();
    ++poses;
    EXPECT_LE(ik_residual(m, C, t.q), 1e-9);
    EXPECT_NEAR(t.margin, max_tension_b(t.q), 1e-9 * t.margin);
    for (int s = 0; s < 12; ++s) {
      // One cable of each layer of platform points (z ~ 0 and z ~ 1): two lengths of one layer
      // fixed leave a near-singular square system.
      int a = cable(rng), b = cable(rng);
      if (!other_layers(m, a, b)) continue;
      if (a > b) std::swap(a, b);
      std::vector<double> q = t.q;
      const std::vector<double> L0 = {t.q[3 * a + 2] + dl(rng), t.q[3 * b + 2] + dl(rng)};
      if (!solve_ik_fixed_l0(m, C, {a, b}, L0, q) || !pulls(q)) continue;
      ++solves;
      EXPECT_LE(ik_residual(m, C, q), 1e-9);
      EXPECT_EQ(q[3 * a + 2], L0[0]);
      EXPECT_GE(max_tension_b(q), t.margin * (1.0 - 1e-9)) << "pose " << C.transpose();
    }
  }
  EXPECT_EQ(poses, 8);
  EXPECT_GE(solves, 40);
}

void expect_outside(const CdprModel& m, const Eigen::Vector3d& C, int min_solves) {
  const TensionMargin out = tension_margin(m, C);
  ASSERT_TRUE(out.ok);
  EXPECT_GT(out.margin, kT);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> dl(-1e-3, 1e-3);
  int solves = 0;
  for (int a = 0; a < 8; ++a)
    for (int b = a + 1; b < 8; ++b)
      for (int s = 0; s < 4 && other_layers(m, a, b); ++s) {
        std::vector<double> q = out.q;
        const std::vector<double> L0 = {out.q[3 * a + 2] + dl(rng), out.q[3 * b + 2] + dl(rng)};
        if (!solve_ik_fixed_l0(m, C, {a, b}, L0, q) || !pulls(q)) continue;
        ++solves;
        EXPECT_GT(max_tension_b(q), kT);
        EXPECT_GE(max_tension_b(q), out.margin * (1.0 - 1e-9));
      }
  EXPECT_GE(solves, min_solves) << "at " << C.transpose();
}

// Inside (margin < T): the argmin is an IK solution with every tension below T. Outside
// (margin > T): no IK solution reached by fixed-L0 Newton from nearby lengths has every tension
// below T.
TEST(TensionMargin, InsideAndOutside) {
  const CdprModel cal(robot("cogiro-calibrated.json"));
  const TensionMargin in = tension_margin(cal, kStart);
  ASSERT_TRUE(in.ok);
  EXPECT_LT(in.margin, kT);
  const IkSolution d = describe_ik(cal, kStart, in.q);
  EXPECT_LE(d.residual, 1e-9);
  for (const CableReport& c : d.cables) {
    EXPECT_LT(c.tension_B, kT);
    EXPECT_GT(c.Fx, 0.0);
  }

  // Outside: Table II at the start pose (a nearly slack cable, Fx ~ 0.6 N, makes most square
  // systems ill-conditioned there), and the calibrated robot at (3, 3, 2) (margin ~ 494 N).
  const CdprModel tab(robot("cogiro.json"));
  expect_outside(tab, kStart, 6);
  expect_outside(cal, Eigen::Vector3d(3.0, 3.0, 2.0), 20);
}

// The multipliers solved at the argmin agree with Ipopt's; the interval Krawczyk enclosure over a
// small box around it contains them and proves them positive.
TEST(MinMaxMultipliers, FloatingAndCertified) {
  const CdprModel m(robot("cogiro-calibrated.json"));
  const TensionMargin t = tension_margin(m, kStart);
  ASSERT_TRUE(t.ok);
  ASSERT_EQ(t.active.size(), 3u);
  const MinMaxMultipliers mm = minmax_multipliers(m, kStart, t.q, t.active);
  ASSERT_TRUE(mm.ok);
  EXPECT_LE(mm.residual, 1e-8);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(mm.lambda[a], t.multipliers[t.active[a]], 1e-5);
  std::vector<Interval> box;
  for (double v : t.q) box.push_back(Interval(v - 1e-9 * (1 + std::fabs(v)), v + 1e-9 * (1 + std::fabs(v))));
  const CertifiedMultipliers cm = certified_minmax_multipliers(m, kStart, box, t.active);
  ASSERT_TRUE(cm.certified) << cm.status;
  EXPECT_TRUE(cm.all_positive());
  for (int a = 0; a < 3; ++a) {
    EXPECT_LE(cm.lambda[a].lo(), mm.lambda[a]);
    EXPECT_GE(cm.lambda[a].hi(), mm.lambda[a]);
  }
  // Another triplet (cable 6 instead of 8) is not stationary with positive multipliers here:
  // its least-squares residual is large, or a multiplier is negative.
  const MinMaxMultipliers other = minmax_multipliers(m, kStart, t.q, {1, 5, 6});
  bool negative = false;
  for (double l : other.lambda) negative = negative || l < 0.0;
  EXPECT_TRUE(other.residual > 1e-6 || negative);
  // Inclusion for an arbitrary triplet: the enclosure holds the floating solution.
  const CertifiedMultipliers co = certified_minmax_multipliers(m, kStart, box, {1, 5, 6});
  if (co.certified)
    for (int a = 0; a < 3; ++a) {
      EXPECT_LE(co.lambda[a].lo(), other.lambda[a]);
      EXPECT_GE(co.lambda[a].hi(), other.lambda[a]);
    }
  EXPECT_THROW(minmax_multipliers(m, kStart, t.q, {1, 1, 6}), std::invalid_argument);
  EXPECT_THROW(minmax_multipliers(m, kStart, t.q, {9}), std::invalid_argument);
}

// Brute force for n = 8: tau = tau_p + N a over the 2-dimensional null space; the minimum of
// the convex piecewise-linear max_i tau_i over {tau >= 0} is at a vertex of the arrangement of
// the lines tau_i = 0 and tau_i = tau_j. Every pairwise intersection is tried.
double brute_force_ideal(const CdprModel& m, const Eigen::Vector3d& C) {
  const Eigen::MatrixXd W = ideal_wrench_matrix(m, C);
  Eigen::Matrix<double, 6, 1> rhs;
  rhs << -m.f_ext, -m.m_ext;
  Eigen::FullPivLU<Eigen::MatrixXd> lu(W);
  const Eigen::MatrixXd N = lu.kernel();
  const Eigen::VectorXd tp = W.completeOrthogonalDecomposition().solve(rhs);
  std::vector<Eigen::Vector3d> lines;  // c . a = d as (c0, c1, d)
  for (int i = 0; i < 8; ++i) lines.push_back({N(i, 0), N(i, 1), -tp(i)});
  for (int i = 0; i < 8; ++i)
    for (int j = i + 1; j < 8; ++j) lines.push_back({N(i, 0) - N(j, 0), N(i, 1) - N(j, 1), tp(j) - tp(i)});
  double best = INFINITY;
  for (std::size_t p = 0; p < lines.size(); ++p)
    for (std::size_t r = p + 1; r < lines.size(); ++r) {
      Eigen::Matrix2d A;
      A << lines[p](0), lines[p](1), lines[r](0), lines[r](1);
      if (std::fabs(A.determinant()) < 1e-14) continue;
      const Eigen::Vector2d a = A.inverse() * Eigen::Vector2d(lines[p](2), lines[r](2));
      const Eigen::VectorXd t = tp + N * a;
      if (t.minCoeff() < -1e-9 * m.weight()) continue;
      best = std::min(best, t.maxCoeff());
    }
  return best;
}

TEST(IdealMargin, AgreesWithBruteForceVertexEnumeration) {
  for (const char* f : {"cogiro.json", "cogiro-calibrated.json"}) {
    const CdprModel m(robot(f));
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> ux(-6.0, 6.0), uy(-4.5, 4.5);
    int feasible = 0, infeasible = 0;
    for (int k = 0; k < 25; ++k) {
      const Eigen::Vector3d C = k == 0 ? kStart : Eigen::Vector3d(ux(rng), uy(rng), 2.0);
      const IdealMargin im = ideal_margin(m, C);
      const double bf = brute_force_ideal(m, C);
      if (!std::isfinite(bf)) {
        EXPECT_FALSE(im.ok) << f << " at " << C.transpose() << ": LP margin " << im.margin;
        ++infeasible;
        continue;
      }
      ASSERT_TRUE(im.ok) << f << " at " << C.transpose() << ": " << im.status << ", brute force " << bf;
      ++feasible;
      EXPECT_NEAR(im.margin, bf, 1e-6 * bf) << f << " at " << C.transpose();
      // The LP's tensions balance the platform.
      const Eigen::VectorXd t = Eigen::Map<const Eigen::VectorXd>(im.tension.data(), 8);
      Eigen::Matrix<double, 6, 1> w;
      w << m.f_ext, m.m_ext;
      EXPECT_LE((ideal_wrench_matrix(m, C) * t + w).norm(), 1e-6 * m.weight());
      EXPECT_FALSE(im.active.empty());
    }
    EXPECT_GE(feasible, 5) << f;
    std::fprintf(stderr, "%s: %d feasible, %d infeasible poses\n", f, feasible, infeasible);
  }
}

// The paper's particular solution: a pair of L0 fixed at the floating values, the square system
// certified by Krawczyk; its box contains the floating solution, and the same system is
// certified again in 128-bit MPFR intervals with an overlapping enclosure.
TEST(ParticularIk, CertifiedBoxContainsTheFloatingSolutionAndRecertifiesInMpfr) {
  const CdprModel m(robot("cogiro-calibrated.json"));
  for (const Eigen::Vector3d& C : {kStart, Eigen::Vector3d(-2.0, 1.0, 2.0), Eigen::Vector3d(2.5, -1.5, 2.0)}) {
    const TensionMargin t = tension_margin(m, C);
    ASSERT_TRUE(t.ok);
    const ParticularIk p = certified_particular_ik(m, C, t.q);
    ASSERT_TRUE(p.certified) << p.status;
    ASSERT_EQ(p.fixed.size(), 2u);
    ASSERT_EQ(p.box.size(), 24u);
    for (int k = 0; k < 24; ++k) {
      EXPECT_LE(p.box[k].lo(), t.q[k]) << k;
      EXPECT_GE(p.box[k].hi(), t.q[k]) << k;
      EXPECT_LE(p.uniqueness[k].lo(), p.box[k].lo());
      EXPECT_GE(p.uniqueness[k].hi(), p.box[k].hi());
    }
    for (int j = 0; j < 2; ++j) EXPECT_EQ(p.box[3 * p.fixed[j] + 2].lo(), p.fixed_L0[j]);
    const IkFixedSystem<8, 2> sys(m, C, {p.fixed[0], p.fixed[1]}, {p.fixed_L0[0], p.fixed_L0[1]});
    std::array<double, 24> qa;
    std::copy(p.q.begin(), p.q.end(), qa.begin());
    MpfrInterval::PrecisionScope bits(128);
    const auto c = verify_root<MpfrInterval>(sys, sys.reduce(qa));
    ASSERT_TRUE(c.certified());
    const auto e = sys.expand(c.enclosure);
    for (int k = 0; k < 24; ++k) {
      EXPECT_LE(e[k].lo_down(), p.box[k].hi());
      EXPECT_GE(e[k].hi_up(), p.box[k].lo());
    }
  }
}

TEST(IkFixedSystem, LayoutAndBadInput) {
  const CdprModel m(robot("cogiro-calibrated.json"));
  const IkFixedSystem<8, 2> s(m, kStart, {1, 5}, {7.5, 8.5});
  std::array<double, 22> x;
  for (int k = 0; k < 22; ++k) x[k] = k;
  const auto q = s.expand(x);
  EXPECT_EQ(q[5], 7.5);
  EXPECT_EQ(q[17], 8.5);
  EXPECT_EQ(q[4], 4.0);
  EXPECT_EQ(q[6], 5.0);
  EXPECT_EQ(s.reduce(q), x);
  EXPECT_THROW((IkFixedSystem<8, 2>(m, kStart, {5, 1}, {1.0, 1.0})), std::invalid_argument);
  EXPECT_THROW((IkFixedSystem<8, 2>(m, kStart, {1, 8}, {1.0, 1.0})), std::invalid_argument);
  std::vector<double> q0(24, 1.0);
  EXPECT_THROW(solve_ik_fixed_l0(m, kStart, {1}, {1.0}, q0), std::invalid_argument);
  EXPECT_THROW(tension_margin(m, Eigen::Vector3d(NAN, 0, 2)), std::invalid_argument);
  const CdprModel six(robot("marionet-crane.json"));
  EXPECT_THROW(tension_margin(six, Eigen::Vector3d(2, 8, 2)), std::invalid_argument);
}

}  // namespace
