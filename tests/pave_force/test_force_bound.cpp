// The outside-cell certificate (robots/force_bound.hpp) and its direction search
// (pave/equilibrium_direction.hpp) against sampled forces, the catenary itself, the certified IK
// enumeration, ideal cables (6 and 8 cables), the derived window and the reach bound.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "catena/pave/equilibrium_direction.hpp"
#include "catena/pave/pave.hpp"
#include "catena/robots/force_bound.hpp"
#include "catena/robots/ideal.hpp"
#include "catena/robots/ik_enumeration.hpp"
#include "catena/robots/robot.hpp"

namespace {

using catena::CdprModel;
using catena::Interval;
using Dir = std::array<double, 6>;

constexpr double kT = 505.0, kZ = 2.0;

const catena::Robot& crane_robot() {
  static const catena::Robot r = catena::load_robot(std::string(CATENA_SOURCE_DIR) + "/robots/marionet-crane.json");
  return r;
}
const CdprModel& crane() {
  static const CdprModel m(crane_robot());
  return m;
}
const CdprModel& ideal_crane() {
  static const CdprModel m = [] {
    catena::Robot r = crane_robot();
    for (catena::Cable& c : r.cables) c.ideal = true;
    return CdprModel(r);
  }();
  return m;
}

Dir random_dir(std::mt19937& rng) {
  std::normal_distribution<double> N(0.0, 1.0);
  Dir d;
  for (double& v : d) v = N(rng);
  return d;
}

// dir . w_i of the force (Fx, Fz) of cable i at pose (x, y), from the model's own equilibrium
// terms (model.hpp), in platform weights.
double dir_dot_cable(const CdprModel& m, int i, double x, double y, double z, double Fx, double Fz, const Dir& dir) {
  double t[8];
  m.cable_terms(i, Fx, Fz, 1.0, x, y, z, t);
  double s = 0.0;
  for (int k = 0; k < 6; ++k) s += dir[k] * t[2 + k];
  return s / m.weight();
}
double dir_dot_ext(const CdprModel& m, const Dir& dir) {
  double s = 0.0;
  for (int k = 0; k < 3; ++k) s += dir[k] * m.f_ext(k) + dir[3 + k] * m.m_ext(k);
  return s / m.weight();
}

// Sampled max over the forces of each cable's sector (radius R) of dir . (sum w_i + w_ext) at one
// pose: the sum of per-cable maxima, each over the origin and a dense fan of the arc.
double sampled_max(const CdprModel& m, double x, double y, double z, double R, const Dir& dir) {
  double total = dir_dot_ext(m, dir);
  for (int i = 0; i < m.n(); ++i) {
    const auto gm = m.geometry<double>(i, x, y, z);
    const double lo = std::atan2(gm.h, gm.d), hi = 0.5 * std::numbers::pi;  // Fz/Fx >= h/d
    double best = 0.0;
    constexpr int kAngles = 2000;
    for (int k = 0; k <= kAngles; ++k) {
      const double th = lo + (hi - lo) * k / kAngles;
      const double Fx = k == kAngles ? 0.0 : R * std::cos(th);
      best = std::max(best, dir_dot_cable(m, i, x, y, z, Fx, R * std::sin(th), dir));
    }
    total += best;
  }
  return total;
}

bool proves_outside(const CdprModel& m, const Interval& x, const Interval& y, double z, double T, bool at_A) {
  const auto dir = catena::pave::equilibrium_direction(m, x.lo() + 0.5 * (x.hi() - x.lo()),
                                                      y.lo() + 0.5 * (y.hi() - y.lo()), z, T, at_A);
  return dir && catena::equilibrium_bound(m, x, y, z, T, at_A, *dir) < 0.0;
}

// model.md's computed value at C = (2, 8, 2): every cable's force at B is no steeper downwards
// than its chord (Fz >= -s Fx, s = -h/d), the catenary's convexity that the sector rests on.
TEST(ForceBound, ModelValueLiesInTheSectors) {
  const CdprModel& m = crane();
  const double Fx[6] = {298.46, 302.73, 191.77, 354.15, 260.77, 143.55};
  const double Fz[6] = {-185.01, -171.84, -168.42, -146.40, -148.29, -161.04};
  const double L0[6] = {10.2225, 14.3313, 11.8654, 12.5102, 10.4431, 7.9787};
  for (int i = 0; i < 6; ++i) {
    const auto gm = m.geometry<double>(i, 2.0, 8.0, 2.0);
    // The values are the IK's: the catenary with them ends at B (to their 5 printed digits).
    const auto e = m.cable_end(i, Fx[i], Fz[i], L0[i]);
    EXPECT_NEAR(e.x, gm.d, 2e-3) << "cable " << i + 1;
    EXPECT_NEAR(e.z, gm.h, 2e-3) << "cable " << i + 1;
    const double s = -gm.h / gm.d;
    EXPECT_GT(Fz[i] + s * Fx[i], 0.0) << "cable " << i + 1;
  }
  // Cable 1: the tangent at B (slope -0.620) is above the chord's (-0.750).
  const auto g1 = m.geometry<double>(0, 2.0, 8.0, 2.0);
  EXPECT_NEAR(Fz[0] / Fx[0], -0.6199, 1e-3);
  EXPECT_NEAR(g1.h / g1.d, -0.7501, 1e-3);
}

// The bound holds every sampled pose and force of the cell; at a point pose it is the maximum
// itself (up to the sampling), so a bound that is merely large does not pass.
TEST(ForceBound, BoundsTheSampledMaximum) {
  const CdprModel& m = crane();
  const auto win = catena::equilibrium_window(m);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  int cells = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const double size = trial % 4 == 0 ? 0.0 : std::pow(10.0, -3.0 + 2.5 * U(rng));
    const double x0 = win[0] + (win[1] - win[0]) * U(rng), y0 = win[2] + (win[3] - win[2]) * U(rng);
    const double wx = size, wy = trial % 4 == 1 ? 0.0 : size;  // points, segments and boxes
    const Interval X(x0, x0 + wx), Y(y0, y0 + wy);
    const Dir dir = random_dir(rng);
    const double bound = catena::equilibrium_bound(m, X, Y, kZ, kT, false, dir);
    ASSERT_TRUE(std::isfinite(bound));
    double sampled = -INFINITY;
    constexpr int kPoses = 4;
    for (int a = 0; a <= kPoses; ++a)
      for (int b = 0; b <= kPoses; ++b)
        sampled = std::max(sampled, sampled_max(m, x0 + wx * a / kPoses, y0 + wy * b / kPoses, kZ, kT, dir));
    EXPECT_GE(bound, sampled) << "cell " << X << " x " << Y;
    if (size == 0.0) {
      EXPECT_LT(bound - sampled, 1e-4 * (1.0 + std::fabs(sampled))) << "point " << x0 << ", " << y0;
    }
    ++cells;
  }
  EXPECT_EQ(cells, 60);
}

// Under the tension at A the bound is never tighter than under the tension at B, equal where
// every B is certainly below its A, and larger where a cable's B may be above its A (z = 9 m:
// cables 1, 4, 5 and 6 end above their anchors).
TEST(ForceBound, TensionAtANeverClaimsMore) {
  const CdprModel& m = crane();
  std::mt19937 rng(11);
  int larger = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const Dir dir = random_dir(rng);
    const Interval X(1.0, 1.2), Y(7.0, 7.3);
    EXPECT_EQ(catena::equilibrium_bound(m, X, Y, kZ, kT, true, dir),
              catena::equilibrium_bound(m, X, Y, kZ, kT, false, dir));
    const double bA = catena::equilibrium_bound(m, X, Y, 9.0, kT, true, dir);
    const double bB = catena::equilibrium_bound(m, X, Y, 9.0, kT, false, dir);
    EXPECT_GE(bA, bB);
    larger += bA > bB;
  }
  EXPECT_GT(larger, 0);
}

// force_radius's claim for B above A, T_B <= T_A + w h, on the catenary itself: random forces
// and lengths with B above A, ends from the closed form (model.md).
TEST(ForceBound, TensionAtBAboveAIsBounded) {
  const CdprModel& m = crane();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const double w = m.cable[0].w;
  int above = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const double L0 = 0.5 + 40.0 * U(rng), Fx = 1.0 + 600.0 * U(rng);
    const double Fz = w * L0 * (0.5 + 3.0 * U(rng)) - 50.0 + 100.0 * U(rng);
    const auto e = m.cable_end(0, Fx, Fz, L0);
    if (!(e.z >= 0.0)) continue;
    ++above;
    const double TA = std::sqrt(catena::tension_a_sq(Fx, Fz, L0, w));
    const double TB = std::sqrt(catena::tension_b_sq(Fx, Fz));
    EXPECT_LE(TB, catena::force_radius(m, 0, Interval(e.z), TA, true).hi() * (1.0 + 1e-12));
    EXPECT_GE(Fz + (-e.z / e.x) * Fx, -1e-9 * TB);  // the convexity, for B above A too
  }
  EXPECT_GT(above, 200);
}

// Where the relaxation proves a pose of the paper's slice outside (at the point and on a 1 cm
// cell around it), the certified IK enumeration finds no admissible solution; the start pose is
// not proved outside, some poses are.
TEST(ForceBound, AgreesWithTheCertifiedEnumeration) {
  const CdprModel& m = crane();
  const auto win = catena::equilibrium_window(m);
  EXPECT_FALSE(proves_outside(m, Interval(2.0), Interval(8.0), kZ, kT, false));
  EXPECT_FALSE(proves_outside(m, Interval(2.0), Interval(8.0), kZ, kT, true));
  int proven = 0, with_solutions = 0;
  for (int a = 0; a < 8; ++a)
    for (int b = 0; b < 5; ++b) {
      const double x = win[0] + (win[1] - win[0]) * (a + 0.5) / 8, y = win[2] + (win[3] - win[2]) * (b + 0.5) / 5;
      const bool point = proves_outside(m, Interval(x), Interval(y), kZ, kT, false);
      const bool cell = proves_outside(m, Interval(x - 0.005, x + 0.005), Interval(y - 0.005, y + 0.005), kZ, kT, false);
      EXPECT_TRUE(point || !cell) << x << ", " << y;  // a cell proved outside holds its centre
      if (!point) continue;
      ++proven;
      const auto en = catena::enumerate_ik(m, Eigen::Vector3d(x, y, kZ), kT);
      EXPECT_TRUE(en.solutions.empty()) << "proved outside at " << x << ", " << y;
      with_solutions += !en.solutions.empty();
    }
  EXPECT_GT(proven, 5);
  EXPECT_EQ(with_solutions, 0);
  const auto en = catena::enumerate_ik(m, Eigen::Vector3d(2.0, 8.0, kZ), kT);
  EXPECT_FALSE(en.solutions.empty());  // the start pose is inside: the enumeration is not vacuous
}

// Ideal cables with tensions in (0, T) balance the platform: their forces lie on the sectors'
// chord edges, so no direction proves such a pose outside.
TEST(ForceBound, IdealTensionsAreNeverExcluded) {
  const CdprModel& m = ideal_crane();
  // A window around the start pose: the ideal cables balance the platform within 505 N over a
  // few square metres only.
  const std::array<double, 4> win{-1.0, 5.0, 4.0, 12.0};
  std::mt19937 rng(3);
  int balanced = 0, unbalanced_proven = 0;
  for (int a = 0; a < 12; ++a)
    for (int b = 0; b < 12; ++b) {
      const double x = win[0] + (win[1] - win[0]) * (a + 0.5) / 12, y = win[2] + (win[3] - win[2]) * (b + 0.5) / 12;
      const auto t = catena::ideal_tensions(m, Eigen::Vector3d(x, y, kZ));
      bool ok = bool(t);
      for (int i = 0; ok && i < 6; ++i) ok = (*t)(i) > 0.0 && (*t)(i) < kT;
      if (!ok) {
        unbalanced_proven += proves_outside(m, Interval(x), Interval(y), kZ, kT, false);
        continue;
      }
      ++balanced;
      EXPECT_FALSE(catena::pave::equilibrium_direction(m, x, y, kZ, kT, false)) << x << ", " << y;
      EXPECT_FALSE(catena::pave::equilibrium_direction(m, x, y, kZ, kT, true)) << x << ", " << y;
      for (int k = 0; k < 10; ++k)
        EXPECT_GE(catena::equilibrium_bound(m, Interval(x), Interval(y), kZ, kT, false, random_dir(rng)), 0.0);
    }
  EXPECT_GT(balanced, 20);
  EXPECT_GT(unbalanced_proven, 5);  // and the relaxation is not vacuous for ideal cables either
}

// Eight cables (calibrated COGIRO): where straight cables balance the platform within the limit
// (ideal_margin, any n), their forces lie in the sectors of the sagging model too, so no pose is
// proved outside there; the start pose (0, 0) is such a pose.
TEST(ForceBound, IdealMarginOfEightCables) {
  const CdprModel m(catena::load_robot(std::string(CATENA_SOURCE_DIR) + "/robots/cogiro-calibrated.json"));
  constexpr double T = 470.0;
  const auto win = catena::equilibrium_window(m);
  std::mt19937 rng(13);
  int balanced = 0, proven = 0;
  for (int a = 0; a < 9; ++a)
    for (int b = 0; b < 9; ++b) {
      const double x = win[0] + (win[1] - win[0]) * (a + 0.5) / 9, y = win[2] + (win[3] - win[2]) * (b + 0.5) / 9;
      const bool by_direction = bool(catena::pave::equilibrium_direction(m, x, y, kZ, T, false));
      proven += by_direction;
      const catena::IdealMargin im = catena::ideal_margin(m, Eigen::Vector3d(x, y, kZ));
      if (!im.ok || !(im.margin < T)) continue;
      ++balanced;
      EXPECT_FALSE(by_direction) << x << ", " << y << ": straight cables need " << im.margin << " N";
      for (int k = 0; k < 10; ++k)
        EXPECT_GE(catena::equilibrium_bound(m, Interval(x), Interval(y), kZ, T, false, random_dir(rng)), 0.0);
    }
  EXPECT_GT(balanced, 5);
  EXPECT_GT(proven, 5);
  EXPECT_FALSE(catena::pave::equilibrium_direction(m, 0.0, 0.0, kZ, T, false));
  EXPECT_FALSE(catena::pave::equilibrium_direction(m, 0.0, 0.0, kZ, T, true));
}

// Just outside the derived window every cable pulls the platform back towards the window: the
// horizontal direction across that side, tilted by eps against gravity, proves a 1 cm cell outside
// (and the search finds a direction too).
TEST(ForceBound, ProvesTheDerivedWindow) {
  const CdprModel& m = crane();
  const auto win = catena::equilibrium_window(m);
  const double eps = 1e-6, gap = 1e-3, c = 0.01;
  for (int k = 0; k <= 10; ++k) {
    const double ty = win[2] + (win[3] - win[2]) * k / 10, tx = win[0] + (win[1] - win[0]) * k / 10;
    struct Side {
      Interval x, y;
      Dir dir;
    };
    const Side sides[4] = {
        {Interval(win[1] + gap, win[1] + gap + c), Interval(ty, ty + c), {1, 0, eps, 0, 0, 0}},
        {Interval(win[0] - gap - c, win[0] - gap), Interval(ty, ty + c), {-1, 0, eps, 0, 0, 0}},
        {Interval(tx, tx + c), Interval(win[3] + gap, win[3] + gap + c), {0, 1, eps, 0, 0, 0}},
        {Interval(tx, tx + c), Interval(win[2] - gap - c, win[2] - gap), {0, -1, eps, 0, 0, 0}}};
    for (const Side& s : sides) {
      EXPECT_LT(catena::equilibrium_bound(m, s.x, s.y, kZ, kT, false, s.dir), 0.0) << s.x << " x " << s.y;
      EXPECT_LT(catena::equilibrium_bound(m, s.x, s.y, kZ, kT, true, s.dir), 0.0) << s.x << " x " << s.y;
      // The search's direction at the cell's lower corner: near the window's corner (9.321, -2.552),
      // an anchor's own point, cable 2 is nearly vertical and its direction turns over a 1 cm
      // cell, so a direction found for one pose need not hold for the whole cell.
      EXPECT_TRUE(proves_outside(m, Interval(s.x.lo()), Interval(s.y.lo()), kZ, kT, false)) << s.x << " x " << s.y;
    }
  }
  // Inside the window that direction proves nothing: the side's extreme anchor pulls outwards.
  const Interval X(win[1] - gap - c, win[1] - gap), Y(0.5 * (win[2] + win[3]));
  EXPECT_GE(catena::equilibrium_bound(m, X, Y, kZ, kT, false, {1, 0, eps, 0, 0, 0}), 0.0);
}

// A cable that cannot reach: cable 1 at L_max = 10 m far from its anchor; never where a cable end
// of an admissible force and L0 <= L_max lies (the poses built from the catenary's closed form),
// nor at model.md's pose (L0_1 = 10.2225 m) with L_max = 10.3 m.
TEST(ForceBound, CableCannotReach) {
  for (const CdprModel* m : {&crane(), &ideal_crane()})
    EXPECT_TRUE(catena::cable_cannot_reach(*m, 0, Interval(9.0, 9.5), Interval(19.0, 19.5), kZ, kT, 10.0));
  const CdprModel& m = crane();
  EXPECT_FALSE(catena::cable_cannot_reach(m, 0, Interval(2.0), Interval(8.0), kZ, kT, 10.3));
  // The ideal cable is as long as its chord, 11.4257 m at that pose.
  const auto g1 = m.geometry<double>(0, 2.0, 8.0, kZ);
  const double chord = std::hypot(g1.d, g1.h);
  EXPECT_NEAR(chord, 11.4257, 1e-4);
  EXPECT_FALSE(catena::cable_cannot_reach(ideal_crane(), 0, Interval(2.0), Interval(8.0), kZ, kT, chord));
  EXPECT_TRUE(catena::cable_cannot_reach(ideal_crane(), 0, Interval(2.0), Interval(8.0), kZ, kT, chord * (1 - 1e-9)));
  EXPECT_FALSE(catena::cable_cannot_reach(m, 0, Interval(1.9, 2.1), Interval(7.9, 8.1), kZ, kT, 10.3));
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (int trial = 0; trial < 500; ++trial) {
    const int i = trial % 6;
    const double L_max = 2.0 + 20.0 * U(rng);
    const double L0 = L_max * (trial % 5 == 0 ? 1.0 : U(rng));
    // Forces within the tension at B, Fx > 0 (the tension at A is then the larger one).
    const double th = std::numbers::pi * (U(rng) - 0.5), tau = kT * (trial % 3 == 0 ? 1.0 : U(rng));
    const double Fx = std::max(1e-3, tau * std::cos(th)), Fz = tau * std::sin(th);
    const auto e = m.cable_end(i, Fx, Fz, L0);
    // A pose C whose B_i lies at that end: B - A = (e.x cos phi, e.x sin phi, e.z).
    const double phi = 2.0 * std::numbers::pi * U(rng);
    const Eigen::Vector3d C =
        m.A[i] + Eigen::Vector3d(e.x * std::cos(phi), e.x * std::sin(phi), e.z) - m.r[i];
    EXPECT_FALSE(catena::cable_cannot_reach(m, i, Interval(C.x()), Interval(C.y()), C.z(), kT, L_max))
        << "cable " << i + 1 << " L0 " << L0 << " F " << Fx << ", " << Fz;
  }
}

// Many calls, for timing by hand (`time ... --gtest_filter=*ManyCalls*`): a 40 x 40 grid over the
// window, each pose searched under both tension forms.
TEST(EquilibriumDirection, ManyCalls) {
  const CdprModel& m = crane();
  const auto win = catena::equilibrium_window(m);
  int found = 0;
  for (int a = 0; a < 40; ++a)
    for (int b = 0; b < 40; ++b) {
      const double x = win[0] + (win[1] - win[0]) * (a + 0.5) / 40, y = win[2] + (win[3] - win[2]) * (b + 0.5) / 40;
      for (bool at_A : {false, true}) found += bool(catena::pave::equilibrium_direction(m, x, y, kZ, kT, at_A));
    }
  EXPECT_GT(found, 100);
  EXPECT_LT(found, 3200);
}

}  // namespace
