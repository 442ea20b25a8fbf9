// The CDPR model and its systems: the values of model.md, equilibrium of returned solutions,
// the ideal-cable limit, the inclusion property of every residual system, the inner Jacobian of
// the singular system.
#include <gtest/gtest.h>

#include <random>

#include "catena/interval/jacobian.hpp"
#include "catena/robots/ik.hpp"
#include "catena/robots/systems.hpp"
#include "catena/solvers/kinsol.hpp"

namespace {

using namespace catena;

Robot robot(const char* name) { return load_robot(std::string(CATENA_SOURCE_DIR "/robots/") + name); }

const Eigen::Vector3d kPose(2.0, 8.0, 2.0);

// Four significant digits, as model.md prints them.
void expect_4_digits(double got, double want, const std::string& what) {
  EXPECT_NEAR(got, want, 0.5 * std::pow(10.0, std::floor(std::log10(std::fabs(want))) - 3) + 1e-12)
      << what;
}

TEST(Model, MarionetCraneAtTheReferencePoseMatchesModelMd) {
  const CdprModel m(robot("marionet-crane.json"));
  const IkSolution s = solve_ik(m, kPose);
  const double Fx[] = {298.46, 302.73, 191.77, 354.15, 260.77, 143.55};
  const double Fz[] = {-185.01, -171.84, -168.42, -146.40, -148.29, -161.04};
  const double L0[] = {10.2225, 14.3313, 11.8654, 12.5102, 10.4431, 7.9787};
  const double TB[] = {351.15, 348.10, 255.23, 383.21, 299.99, 215.73};
  ASSERT_EQ(s.cables.size(), 6u);
  for (int i = 0; i < 6; ++i) {
    const std::string c = "cable " + std::to_string(i + 1);
    expect_4_digits(s.cables[i].Fx, Fx[i], c + " Fx");
    expect_4_digits(s.cables[i].Fz, Fz[i], c + " Fz");
    expect_4_digits(s.cables[i].L0, L0[i], c + " L0");
    expect_4_digits(s.cables[i].tension_B, TB[i], c + " T_B");
    EXPECT_LT(s.cables[i].tension_B, 505.0);
    EXPECT_GT(s.cables[i].tension_A, s.cables[i].tension_B);  // the tension is largest at A
  }
  EXPECT_LE(s.residual_equilibrium, 1e-9);
  EXPECT_LE(s.residual_cables, 1e-9);
  // The ideal-cable tensions of model.md.
  const std::vector<double> qi = ideal_ik(m, kPose);
  const double ideal[] = {279.49, 311.30, 234.35, 285.61, 296.38, 178.33};
  for (int i = 0; i < 6; ++i)
    expect_4_digits(std::hypot(qi[3 * i], qi[3 * i + 1]), ideal[i], "ideal " + std::to_string(i + 1));
}

// Returned solutions balance the platform to 1e-9 of its weight, at random slice poses.
TEST(Model, SolutionsSatisfyEquilibrium) {
  const CdprModel m(robot("marionet-crane.json"));
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> ux(0.5, 4.0), uy(4.0, 12.0);
  int solved = 0;
  for (int k = 0; k < 40; ++k) {
    const Eigen::Vector3d C(ux(rng), uy(rng), 2.0);
    try {
      const IkSolution s = solve_ik(m, C);
      // Recompute the equilibrium from the cable forces, in newtons.
      Eigen::Vector3d f = m.f_ext, mo = m.m_ext;
      for (int i = 0; i < 6; ++i) {
        const auto g = m.geometry(i, C.x(), C.y(), C.z());
        const Eigen::Vector3d F(-s.q[3 * i] * g.ux, -s.q[3 * i] * g.uy, -s.q[3 * i + 1]);
        f += F;
        mo += m.r[i].cross(F);
      }
      EXPECT_LE(f.norm(), 1e-9 * m.weight());
      EXPECT_LE(mo.norm(), 1e-9 * m.weight());
      EXPECT_LE(s.residual, 1e-9);
      for (const auto& c : s.cables) EXPECT_GT(c.Fx, 0.0);
      ++solved;
    } catch (const PoseOutsideWorkspace& e) {
      EXPECT_NE(std::string(e.what()).find("is outside the workspace: "), std::string::npos);
    }
  }
  EXPECT_GE(solved, 20);  // the rest: a cable would have to push (checked above)
}

// mu -> 0, E -> infinity: the sagging IK tends to the ideal-cable IK.
TEST(Model, IdealLimit) {
  Robot r = robot("marionet-crane.json");
  Robot light = r, ideal = r;
  for (auto& c : light.cables) {
    c.mu = 1e-9;
    c.E = 1e15;
  }
  for (auto& c : ideal.cables) c.ideal = true;
  const CdprModel ml(light), mi(ideal);
  for (const Eigen::Vector3d& C : {kPose, Eigen::Vector3d(1.5, 7.0, 2.0), Eigen::Vector3d(2.5, 9.0, 3.0)}) {
    const IkSolution sl = solve_ik(ml, C), si = solve_ik(mi, C);
    const std::vector<double> qi = ideal_ik(mi, C);
    for (int i = 0; i < 6; ++i) {
      const double t_ideal = std::hypot(qi[3 * i], qi[3 * i + 1]);
      EXPECT_NEAR(sl.cables[i].tension_B, t_ideal, 1e-6 * t_ideal) << i;
      EXPECT_NEAR(si.cables[i].tension_B, t_ideal, 1e-9 * t_ideal) << i;
      // L0 = L / (1 + t / EA0) up to the negligible sag.
      const double L = (C + ml.r[i] - ml.A[i]).norm();
      EXPECT_NEAR(sl.cables[i].L0, L / (1.0 + t_ideal / ml.cable[i].EA0), 1e-9 * L) << i;
    }
  }
  // The paper's heavy cables are far from that limit: this pose's tensions differ by > 1 %.
  const IkSolution heavy = solve_ik(CdprModel(r), kPose);
  EXPECT_GT(std::fabs(heavy.cables[3].tension_B - solve_ik(mi, kPose).cables[3].tension_B), 10.0);
}

TEST(Model, EightCablesMinMaxSolution) {
  const CdprModel m(robot("cogiro-calibrated.json"));
  const Eigen::Vector3d C(0.0, 0.0, 2.0);
  const IkSolution s = solve_ik(m, C);
  EXPECT_LE(s.residual, 1e-9);
  EXPECT_LE(s.residual_equilibrium, 1e-9);
  for (const auto& c : s.cables) EXPECT_GT(c.Fx, 0.0);
  // No other solution met on the way has a smaller largest tension.
  const IkSolution other = solve_ik_from(m, C, ideal_ik(m, C));
  EXPECT_LE(s.max_tension, other.max_tension + 1e-6);
  EXPECT_LT(s.max_tension, 470.0);
  // From a neighbouring solution, on the same branch.
  const IkSolution near = solve_ik_from(m, C + Eigen::Vector3d(0.05, 0.0, 0.0), s.q);
  EXPECT_LE(near.residual, 1e-9);
}

TEST(Model, NeighbouringSolutionAndKinsol) {
  const CdprModel m(robot("marionet-crane.json"));
  const IkSolution s = solve_ik(m, kPose);
  const IkSolution t = solve_ik_from(m, kPose + Eigen::Vector3d(0.02, -0.01, 0.0), s.q);
  EXPECT_LE(t.residual, 1e-10);
  EXPECT_NEAR(t.cables[0].Fx, s.cables[0].Fx, 5.0);
  // KINSOL with a line search from a poor guess (cable lengths 30 % too long).
  IkSystem<6> sys(m, kPose);
  std::array<double, 18> x;
  for (int k = 0; k < 18; ++k) x[k] = s.q[k] * (k % 3 == 2 ? 1.3 : 0.7);
  const KinsolResult r = kinsol_solve(sys, x);
  EXPECT_TRUE(r.converged) << r.message;
  for (int k = 0; k < 18; ++k) EXPECT_NEAR(x[k], s.q[k], 1e-6 * (1 + std::fabs(s.q[k])));
}

TEST(Model, PoseOutsideTheWorkspaceIsReported) {
  const CdprModel m(robot("marionet-crane.json"));
  try {
    solve_ik(m, Eigen::Vector3d(40.0, 8.0, 2.0));  // far outside the winches
    FAIL() << "expected PoseOutsideWorkspace";
  } catch (const PoseOutsideWorkspace& e) {
    EXPECT_EQ(std::string(e.what()).rfind("pose (40,8,2) is outside the workspace: ", 0), 0u) << e.what();
  }
}

// ---- inclusion: for random x in X, f(x) in F(X) and J(x) in J(X), for every system -----------

template <class S>
void expect_inclusion(const S& sys, const std::array<double, S::N>& centre,
                      const std::array<double, S::N>& radius, int samples = 40) {
  std::array<Interval, S::N> X;
  for (int k = 0; k < S::N; ++k) X[k] = Interval(centre[k] - radius[k], centre[k] + radius[k]);
  Eigen::Matrix<Interval, S::M, 1> F;
  Eigen::Matrix<Interval, S::M, S::N> JX;
  evaluate_with_jacobian(sys, X, F, JX);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int bad = 0;
  for (int s = 0; s < samples; ++s) {
    std::array<double, S::N> x;
    for (int k = 0; k < S::N; ++k) x[k] = centre[k] + radius[k] * u(rng);
    Eigen::Matrix<double, S::M, 1> f;
    Eigen::Matrix<double, S::M, S::N> J;
    evaluate_with_jacobian(sys, x, f, J);
    for (int i = 0; i < S::M; ++i) {
      ASSERT_TRUE(F(i).is_bounded()) << i;
      if (!contains(F(i), f(i))) ++bad;
      for (int j = 0; j < S::N; ++j)
        if (!contains(JX(i, j), J(i, j))) ++bad;
    }
  }
  EXPECT_EQ(bad, 0);
}

template <int N>
std::array<double, N> radii(const std::array<double, N>& c, double rel) {
  std::array<double, N> r;
  for (int k = 0; k < N; ++k) r[k] = rel * (std::fabs(c[k]) + 0.1);
  return r;
}

TEST(Inclusion, IkSystem6) {
  const CdprModel m(robot("marionet-crane.json"));
  const IkSolution s = solve_ik(m, kPose);
  IkSystem<6> sys(m, kPose);
  std::array<double, 18> c;
  std::copy(s.q.begin(), s.q.end(), c.begin());
  expect_inclusion(sys, c, radii<18>(c, 1e-3));
}

TEST(Inclusion, BorderSystems6) {
  const CdprModel m(robot("marionet-crane.json"));
  const IkSolution s = solve_ik(m, kPose);
  BorderSystem<6, 1> arc(m, {Limit{LimitKind::tension_b, 3, 505.0}}, kPose, 0);
  std::array<double, 19> c1;
  std::copy(s.q.begin(), s.q.end(), c1.begin());
  c1[18] = kPose.x();
  expect_inclusion(arc, c1, radii<19>(c1, 1e-3));
  // The leading equation is H_j / T^2 - 1.
  std::array<double, 19> f1;
  arc(c1, f1);
  EXPECT_NEAR(f1[18], sqr(s.cables[3].tension_B / 505.0) - 1.0, 1e-14);

  BorderSystem<6, 2> end(m, {Limit{LimitKind::tension_a, 1, 505.0}, Limit{LimitKind::altitude, 2, 0.0}}, kPose);
  std::array<double, 20> c2;
  std::copy(s.q.begin(), s.q.end(), c2.begin());
  c2[18] = kPose.x();
  c2[19] = kPose.y();
  expect_inclusion(end, c2, radii<20>(c2, 1e-3));
  std::array<double, 20> f2;
  end(c2, f2);
  EXPECT_NEAR(f2[18], sqr(s.cables[1].tension_A / 505.0) - 1.0, 1e-14);
  EXPECT_NEAR(f2[19], s.cables[2].lowest_z, 1e-12);
}

TEST(Inclusion, BorderSystem8) {
  const CdprModel m(robot("cogiro-calibrated.json"));
  const Eigen::Vector3d C(0.0, 0.0, 2.0);
  const IkSolution s = solve_ik(m, C);
  BorderSystem<8, 3> sys(m, {Limit{LimitKind::tension_b, 1, 470.0}, Limit{LimitKind::length, 2, 20.0},
                             Limit{LimitKind::altitude, 3, 0.0}}, C, 1);
  std::array<double, 25> c;
  std::copy(s.q.begin(), s.q.end(), c.begin());
  c[24] = C.y();
  expect_inclusion(sys, c, radii<25>(c, 1e-3));
}

TEST(Inclusion, SingularSystem6) {
  const CdprModel m(robot("marionet-crane.json"));
  const IkSolution s = solve_ik(m, kPose);
  std::array<double, 18> normal;
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (double& v : normal) v = u(rng);
  SingularSystem<6> sys(m, kPose, 1, normal);
  std::array<double, 37> c;
  std::copy(s.q.begin(), s.q.end(), c.begin());
  for (int k = 0; k < 18; ++k) c[18 + k] = u(rng);
  c[36] = kPose.y();
  expect_inclusion(sys, c, radii<37>(c, 1e-3), 20);

  // The inner derivative is J_q v, as the outer dual Jacobian of the IK gives it.
  IkSystem<6> ik(m, Eigen::Vector3d(kPose.x(), c[36], kPose.z()));
  std::array<double, 18> q;
  std::copy(c.begin(), c.begin() + 18, q.begin());
  Eigen::Matrix<double, 18, 1> f;
  Eigen::Matrix<double, 18, 18> J;
  evaluate_with_jacobian(ik, q, f, J);
  Eigen::Matrix<double, 18, 1> v;
  for (int k = 0; k < 18; ++k) v(k) = c[18 + k];
  const Eigen::Matrix<double, 18, 1> Jv = J * v;
  std::array<double, 37> g;
  sys(c, g);
  for (int i = 0; i < 18; ++i) {
    EXPECT_NEAR(g[i], f(i), 1e-14 * (1 + std::fabs(f(i))));
    EXPECT_NEAR(g[18 + i], Jv(i), 1e-12 * (1 + std::fabs(Jv(i))));
  }
  double cv = -1.0;
  for (int k = 0; k < 18; ++k) cv += normal[k] * c[18 + k];
  EXPECT_NEAR(g[36], cv, 1e-14);
}

}  // namespace
