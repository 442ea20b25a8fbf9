#include <gtest/gtest.h>

#include "catena/interval/interval.hpp"
#include "catena/interval/selftest.hpp"

namespace {

TEST(Rounding, SelfTestPasses) { EXPECT_EQ(catena::rounding_self_test(), ""); }

TEST(Rounding, OneThirdIsBracketedByAdjacentDoubles) {
  volatile double one = 1.0, three = 3.0;
  const catena::Interval t = catena::Interval(one) / catena::Interval(three);
  EXPECT_LT(t.lo(), t.hi());
  EXPECT_EQ(catena::rounding::next_up(t.lo()), t.hi());
}

}  // namespace
