// Set operations and queries, and the empty / unbounded conventions.
#include <gtest/gtest.h>

#include "catena/interval/interval.hpp"
#include "catena/interval/mpfr_interval.hpp"
#include "reference.hpp"

namespace {

using catena::Interval;
using namespace catena::test;

TEST(SetOps, RandomProperties) {
  Draw draw(test_seed() + 21);
  const Profile p{10.0, {0.0, 1.0}};
  const catena::MpfrInterval::PrecisionScope bits(2200);  // differences of doubles are exact
  long checked = 0;
  for (int i = 0; i < 100000; ++i) {
    const Interval x = draw.interval(p), y = draw.interval(p);
    const double m = catena::mid(x), r = catena::rad(x), w = catena::width(x);
    ASSERT_TRUE(catena::contains(x, m)) << x;
    ASSERT_TRUE(std::isfinite(m));
    // rad bounds the distance from mid to both ends; width bounds hi - lo (exactly checked).
    const catena::MpfrInterval mx(x), mm(m);
    if (x.is_bounded()) {
      ASSERT_LE((mm - catena::MpfrInterval(x.lo())).hi_up(), r);
      ASSERT_LE((catena::MpfrInterval(x.hi()) - mm).hi_up(), r);
      ASSERT_LE((catena::MpfrInterval(x.hi()) - catena::MpfrInterval(x.lo())).hi_up(), w);
      ASSERT_LE(w, std::nextafter(2.0 * r, kInf) * (1 + 1e-15) + 1e-300);
    } else {
      ASSERT_EQ(r, kInf);
      ASSERT_EQ(w, kInf);
    }
    const Interval h = catena::hull(x, y), s = catena::intersect(x, y);
    ASSERT_TRUE(catena::subset(x, h) && catena::subset(y, h));
    ASSERT_TRUE(catena::subset(s, x) && catena::subset(s, y));
    const double v = draw.point(x, p);
    ASSERT_TRUE(catena::contains(x, v));
    ASSERT_EQ(catena::contains(s, v), catena::contains(y, v));
    ASSERT_EQ(catena::disjoint(x, y), s.is_empty());
    ASSERT_LE(catena::mig(x), std::fabs(v));
    ASSERT_GE(catena::mag(x), std::fabs(v));
    const Interval inf = catena::inflate(x, 1e-3, 1e-9);
    ASSERT_TRUE(catena::interior(x, inf) || !std::isfinite(catena::mag(x)) ||
                catena::mag(x) > 1e300);
    ASSERT_TRUE(catena::subset(x, inf));
    ASSERT_EQ(catena::interior(x, y), catena::subset(x, y) &&
                                          (y.lo() < x.lo() || y.lo() == -kInf) &&
                                          (x.hi() < y.hi() || y.hi() == kInf));
    checked += 1;
  }
  std::cout << "[ cases    ] " << checked << " interval pairs\n";
}

TEST(SetOps, EmptyAndUnboundedConventions) {
  const Interval e = Interval::empty(), all = Interval::entire();
  EXPECT_TRUE(e.is_empty());
  EXPECT_TRUE((e + 1.0).is_empty());
  EXPECT_TRUE((e * all).is_empty());
  EXPECT_TRUE(catena::sin(e).is_empty());
  EXPECT_TRUE(catena::sqrt(Interval(-2.0, -1.0)).is_empty());
  EXPECT_EQ(catena::sqrt(Interval(-1.0, 4.0)), Interval(0.0, 2.0));
  EXPECT_TRUE(catena::log(Interval(0.0)).is_empty());
  EXPECT_EQ(catena::log(Interval(0.0, 1.0)).lo(), -kInf);
  EXPECT_TRUE(catena::subset(e, Interval(1.0)));
  EXPECT_FALSE(catena::contains(e, 0.0));
  EXPECT_EQ(catena::hull(e, Interval(1.0)), Interval(1.0));
  EXPECT_TRUE(catena::intersect(Interval(0, 1), Interval(2, 3)).is_empty());
  EXPECT_EQ(catena::mag(e), 0.0);
  EXPECT_EQ(catena::width(e), 0.0);
  // Non-finite doubles become sets of reals.
  EXPECT_EQ(Interval(kInf), Interval(kMax, kInf));
  EXPECT_EQ(Interval(-kInf), Interval(-kInf, -kMax));
  EXPECT_EQ(Interval(std::nan("")), all);
  EXPECT_EQ(Interval::hull(kInf, 1.0), Interval(1.0, kInf));
  // Unbounded arithmetic: no NaN, 0 * inf = 0.
  EXPECT_EQ(all * Interval(0.0), Interval(0.0));
  EXPECT_EQ(all + all, all);
  EXPECT_EQ(all - all, all);
  EXPECT_EQ(Interval(1.0, kInf) * Interval(-2.0, -1.0), Interval(-kInf, -1.0));
  EXPECT_EQ(Interval(1.0) / Interval(0.0, kInf), Interval(0.0, kInf));
  EXPECT_EQ(Interval(-1.0, 1.0) / Interval(-1.0, 1.0), all);
  EXPECT_EQ(Interval(1.0, 2.0) / Interval(-1.0, 0.0), Interval(-kInf, -1.0));
  EXPECT_EQ(Interval(0.0) / Interval(-1.0, 1.0), Interval(0.0));
  EXPECT_TRUE((Interval(1.0) / Interval(0.0)).is_empty());
  EXPECT_EQ(catena::exp(Interval(-kInf, 0.0)).lo(), 0.0);
  EXPECT_EQ(catena::exp(all).hi(), kInf);
  EXPECT_EQ(catena::atan(all), Interval(-catena::kHalfPiHi, catena::kHalfPiHi));
  EXPECT_EQ(catena::sin(all), Interval(-1.0, 1.0));
  EXPECT_EQ(catena::atan2(Interval(0.0), Interval(0.0)).is_empty(), true);
  EXPECT_EQ(catena::atan2(Interval(-1.0, 1.0), Interval(-2.0, -1.0)),
            Interval(-catena::kPiHi, catena::kPiHi));
  EXPECT_TRUE(catena::subset(catena::atan2(Interval(1.0), Interval(1.0)), Interval(0.785, 0.786)));
  EXPECT_EQ(catena::mid(all), 0.0);
  EXPECT_TRUE(std::isfinite(catena::mid(Interval(5.0, kInf))));
  EXPECT_GE(catena::mid(Interval(5.0, kInf)), 5.0);
  EXPECT_TRUE(catena::interior(Interval(0, 1), all));
  EXPECT_FALSE(catena::interior(Interval(0, 1), Interval(0, 2)));
  // Range-reduced sin and cos are tight away from extrema, exact [-1, 1] across them.
  EXPECT_TRUE(catena::subset(catena::sin(Interval(0.1, 0.2)), Interval(0.0998, 0.1987)));
  EXPECT_EQ(catena::sin(Interval(1.0, 2.0)).hi(), 1.0);
  EXPECT_EQ(catena::cos(Interval(3.0, 3.3)).lo(), -1.0);
  EXPECT_LT(catena::cos(Interval(3.0, 3.1)).lo(), -0.99);
  EXPECT_GT(catena::cos(Interval(3.0, 3.1)).lo(), -1.0);
  EXPECT_EQ(catena::cos(Interval(-0.1, 0.1)).hi(), 1.0);
  EXPECT_EQ(catena::cosh(Interval(-1.0, 2.0)).lo(), 1.0);
  EXPECT_EQ(catena::pow(Interval(-2.0, 3.0), 2), Interval(0.0, 9.0));
  EXPECT_EQ(catena::pow(Interval(-2.0, 3.0), 3), Interval(-8.0, 27.0));
  EXPECT_EQ(catena::pow(Interval(-1.0, 1.0), -2), Interval(1.0, kInf));
  EXPECT_EQ(catena::sqr(Interval(-3.0, 2.0)), Interval(0.0, 9.0));
}

}  // namespace
