#include <gtest/gtest.h>

#include <cmath>

#include "catena/solvers/kantorovich.hpp"
#include "test_systems.hpp"

namespace {

using catena::KantorovichStatus;
using catena::kantorovich;
using catena::test::Circle;
using catena::test::ExpCircle;
using catena::test::mp_newton;
using catena::test::NearDouble;
using catena::test::within;

TEST(Kantorovich, CertifiesASimpleZeroAndItsBallContainsTheTrueZero) {
  const Circle sys;
  // Start away from the zero (sqrt2, sqrt2) so that eta and r0 are not negligible.
  const std::array<double, 2> x0{1.45, 1.40};
  const auto r = kantorovich(sys, x0);
  ASSERT_TRUE(r.certified()) << to_string(r.status);
  EXPECT_GT(r.r0, 0.0);
  EXPECT_LE(r.h, 0.5);
  const auto xs = mp_newton(sys, {1.4, 1.4});
  for (int k = 0; k < 2; ++k) EXPECT_TRUE(within(xs[k], x0[k], r.r0)) << k;
  // The other zero (-sqrt2, -sqrt2) is 2.8 away: the uniqueness ball must not reach it.
  EXPECT_LT(r.r_unique, 1.45 + std::sqrt(2.0));
  EXPECT_GE(r.r_unique, r.r0);
}

TEST(Kantorovich, TranscendentalZeroLiesInTheBall) {
  const ExpCircle sys;
  std::array<double, 2> x{0.1, 0.99};
  ASSERT_TRUE(catena::newton(sys, x).converged);
  const auto xs = mp_newton(sys, x);
  for (double off : {1e-3, 1e-6, 0.0}) {
    const std::array<double, 2> x0{x[0] + off, x[1] - off};
    const auto r = kantorovich(sys, x0);
    ASSERT_TRUE(r.certified()) << off << " " << to_string(r.status);
    for (int k = 0; k < 2; ++k) EXPECT_TRUE(within(xs[k], x0[k], r.r0)) << off << " " << k;
  }
}

TEST(Kantorovich, RefusesAtADoubleZero) {
  const NearDouble sys{.c = 0.0};
  for (double off : {1e-3, 1e-8, 0.0}) {
    const auto r = kantorovich(sys, {1.0 + off, 0.0});
    EXPECT_FALSE(r.certified()) << off;
  }
}

TEST(Kantorovich, SeparatesTwoCloseZeros) {
  // Zeros at 1 -+ 1e-3: certified from the right one, with a uniqueness ball that excludes the left.
  const NearDouble sys{.c = 1e-6};
  const auto r = kantorovich(sys, {1.0 + 1e-3 + 1e-7, 0.0});
  ASSERT_TRUE(r.certified()) << to_string(r.status);
  EXPECT_GE(r.r0, 1e-7 * 0.99);
  EXPECT_LT(r.r_unique, 2e-3 + 1e-7);
  // Halfway between them nothing can be certified.
  EXPECT_FALSE(kantorovich(sys, {1.0, 0.0}).certified());
}

TEST(Kantorovich, RefusesWhereNoZeroIsNear) {
  const NearDouble sys{.c = -1e-4};  // (x-1)^2 = -1e-4: no real zero
  for (double x : {1.0, 1.01, 1.1, 2.0}) EXPECT_FALSE(kantorovich(sys, {x, 0.0}).certified()) << x;
  EXPECT_FALSE(kantorovich(Circle{}, {0.0, 0.0}).certified());
}

TEST(Kantorovich, ScalingKeepsTheZeroInTheScaledBall) {
  const Circle sys{.r = 400.0};  // zero at (282.84..., 282.84...)
  const std::array<double, 2> x0{282.9, 282.8};
  catena::KantorovichOptions opt;
  opt.scale = {256.0, 256.0};
  const auto r = kantorovich(sys, x0, opt);
  ASSERT_TRUE(r.certified());
  const auto xs = mp_newton(sys, {282.8, 282.8});
  for (int k = 0; k < 2; ++k) EXPECT_TRUE(within(xs[k], x0[k], 256.0 * r.r0));
}

// The system of the step helper: circle of radius p and the diagonal, parametrised by p.
TEST(KantorovichStep, FollowsTheZeroAlongTheParameter) {
  auto make = [](double p) { return Circle{.r = p}; };
  double p = 2.0;
  std::array<double, 2> x{std::sqrt(2.0), std::sqrt(2.0)};
  int steps = 0;
  while (p < 4.0 && steps < 100) {
    const auto st = catena::kantorovich_step(make, p, x, 4.0 - p);
    ASSERT_TRUE(st.certified);
    ASSERT_TRUE(st.newton_converged);
    EXPECT_TRUE(st.newton_in_ball);
    p += st.eps;
    x = st.x_next;
    EXPECT_NEAR(x[0], p / std::sqrt(2.0), 1e-12);
    ++steps;
  }
  EXPECT_DOUBLE_EQ(p, 4.0);
  EXPECT_LT(steps, 100);
}

// x^2 = p has a fold at p = 0: a certified step from p > 0 never crosses it.
struct Fold {
  static constexpr int M = 2, N = 2;
  double p;
  template <class T>
  void operator()(const std::array<T, 2>& x, std::array<T, 2>& f) const {
    f[0] = x[0] * x[0] - p;
    f[1] = x[1] - x[0];
  }
};

TEST(KantorovichStep, NeverStepsAcrossAFold) {
  auto make = [](double p) { return Fold{p}; };
  double p = 1.0;
  std::array<double, 2> x{1.0, 1.0};
  for (int i = 0; i < 40; ++i) {
    const auto st = catena::kantorovich_step(make, p, x, -1.0);
    if (!st.certified) break;
    EXPECT_GT(p + st.eps, 0.0);
    EXPECT_LT(st.eps, 0.0);
    p += st.eps;
    x = st.x_next;
  }
  EXPECT_GT(p, 0.0);
  EXPECT_LT(p, 1e-3);  // it does get close
}

}  // namespace
