#include <gtest/gtest.h>

#include <cmath>

#include "catena/solvers/krawczyk.hpp"
#include "catena/solvers/newton.hpp"
#include "test_systems.hpp"

namespace {

using catena::Interval;
using catena::RootTestMethod;
using catena::VerifyStatus;
using catena::test::Circle;
using catena::test::ExpCircle;
using catena::test::mp_newton;
using catena::test::MpReal;
using catena::test::NearDouble;

// The true zero lies in the enclosure (decided in MPFR against the interval's endpoints).
template <std::size_t N>
bool encloses(const std::array<Interval, N>& X, const std::array<MpReal, N>& z) {
  for (std::size_t k = 0; k < N; ++k)
    if (z[k] < MpReal(X[k].lo()) || MpReal(X[k].hi()) < z[k]) return false;
  return true;
}

class Methods : public ::testing::TestWithParam<RootTestMethod> {};

TEST_P(Methods, CertifiesSimpleZerosAndEnclosesTheTrueZero) {
  const catena::VerifyOptions opt{.method = GetParam()};
  for (double s : {1.0, -1.0}) {
    const Circle sys;
    const std::array<double, 2> xa{s * std::sqrt(2.0), s * std::sqrt(2.0)};
    const auto c = catena::verify_root<Interval>(sys, xa, opt);
    ASSERT_TRUE(c.certified()) << to_string(c.status);
    EXPECT_TRUE(encloses(c.enclosure, mp_newton(sys, xa)));
    EXPECT_TRUE(catena::subset(c.enclosure, c.uniqueness));
    EXPECT_LT(catena::max_width(c.enclosure), 1e-13);
  }
  const ExpCircle sys;
  std::array<double, 2> x{0.1, 0.99};
  ASSERT_TRUE(catena::newton(sys, x).converged);
  const auto c = catena::verify_root<Interval>(sys, x, opt);
  ASSERT_TRUE(c.certified());
  EXPECT_TRUE(encloses(c.enclosure, mp_newton(sys, x)));
}

TEST_P(Methods, CertifiesFromAPoorApproximationOrNotAtAll) {
  // An approximation off by 1e-6 still gives a valid (wider) box containing the zero.
  const Circle sys;
  const std::array<double, 2> xa{std::sqrt(2.0) + 1e-6, std::sqrt(2.0) - 2e-6};
  const auto c = catena::verify_root<Interval>(sys, xa, {.method = GetParam()});
  if (c.certified()) {
    EXPECT_TRUE(encloses(c.enclosure, mp_newton(sys, {1.4, 1.4})));
  }
}

TEST_P(Methods, RefusesAtADoubleZero) {
  const NearDouble sys{.c = 0.0};
  for (double off : {1e-4, 1e-9, 0.0}) {
    const auto c = catena::verify_root<Interval>(sys, {1.0 + off, 0.0}, {.method = GetParam()});
    EXPECT_FALSE(c.certified()) << off << " " << to_string(c.status);
  }
}

TEST_P(Methods, SeparatesTwoCloseZeros) {
  const NearDouble sys{.c = 1e-8};  // zeros 1 -+ 1e-4
  for (double s : {1.0, -1.0}) {
    const auto c = catena::verify_root<Interval>(sys, {1.0 + s * 1e-4, 0.0}, {.method = GetParam()});
    ASSERT_TRUE(c.certified()) << to_string(c.status);
    EXPECT_TRUE(catena::contains(c.enclosure[0], 1.0 + s * 1e-4));
    EXPECT_FALSE(catena::contains(c.uniqueness[0], 1.0 - s * 1e-4));  // the other zero is outside
  }
  EXPECT_FALSE(catena::verify_root<Interval>(sys, {1.0, 0.0}, {.method = GetParam()}).certified());
}

TEST_P(Methods, RefusesWhereNoZeroIsNear) {
  const NearDouble sys{.c = -1e-4};
  for (double x : {1.0, 1.01, 1.1, 2.0}) {
    const auto c = catena::verify_root<Interval>(sys, {x, 0.0}, {.method = GetParam()});
    EXPECT_FALSE(c.certified()) << x;
  }
  const auto c = catena::verify_root<Interval>(Circle{}, {0.0, 0.0}, {.method = GetParam()});
  EXPECT_EQ(c.status, VerifyStatus::Singular);
}

INSTANTIATE_TEST_SUITE_P(Both, Methods,
                         ::testing::Values(RootTestMethod::Krawczyk, RootTestMethod::HansenSengupta));

TEST(IntervalNewton, BoxTestDecidesUniqueAbsentAndContracted) {
  const Circle sys;
  using B = catena::Box<Interval, 2>;
  const B around{Interval(1.3, 1.5), Interval(1.3, 1.5)};
  const auto u = catena::interval_newton(sys, around);
  EXPECT_EQ(u.status, catena::BoxTest::Unique);
  EXPECT_TRUE(encloses(u.box, mp_newton(sys, {1.4, 1.4})));
  const B away{Interval(0.1, 0.5), Interval(1.3, 1.5)};
  EXPECT_EQ(catena::interval_newton(sys, away).status, catena::BoxTest::NoSolution);
  // A box with both zeros is neither certified nor emptied.
  const B both{Interval(-2, 2), Interval(-2, 2)};
  const auto b = catena::interval_newton(sys, both);
  EXPECT_NE(b.status, catena::BoxTest::Unique);
  EXPECT_NE(b.status, catena::BoxTest::NoSolution);
}

}  // namespace
