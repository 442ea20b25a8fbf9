// Interval results must not depend on the optimisation level: the same operations compiled at
// -O0 and at -O3 (and in this Release test itself) must give bit-identical bounds.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "reference.hpp"

extern "C" void catena_ops_O0(const double* in, int n, std::vector<double>* out);
extern "C" void catena_ops_O3(const double* in, int n, std::vector<double>* out);

namespace {

TEST(OptimisationLevel, O0AndO3GiveIdenticalBounds) {
  catena::test::Draw draw(catena::test::test_seed());
  const catena::test::Profile p{10.0, {0.0, 1.5707963267948966, 709.0, 1e-310}};
  std::vector<double> in;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const catena::Interval x = draw.interval(p);
    in.push_back(x.lo());
    in.push_back(x.hi());
  }
  std::vector<double> o0, o3;
  catena_ops_O0(in.data(), n, &o0);
  catena_ops_O3(in.data(), n, &o3);
  ASSERT_EQ(o0.size(), o3.size());
  ASSERT_GT(o0.size(), std::size_t(n) * 50);
  std::size_t differ = 0;
  for (std::size_t i = 0; i < o0.size(); ++i)
    if (std::memcmp(&o0[i], &o3[i], sizeof(double)) != 0 && ++differ <= 5)
      ADD_FAILURE() << "result " << i << ": -O0 gives " << std::hexfloat << o0[i] << ", -O3 "
                    << o3[i];
  EXPECT_EQ(differ, 0u);
  std::cout << "[ cases    ] " << o0.size() << " bounds compared between -O0 and -O3\n";
  ::testing::Test::RecordProperty("bounds_compared", std::to_string(o0.size()));
}

}  // namespace
