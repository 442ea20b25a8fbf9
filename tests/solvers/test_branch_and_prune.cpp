#include <gtest/gtest.h>

#include <Eigen/LU>
#include <random>

#include "catena/solvers/branch_and_prune.hpp"
#include "catena/solvers/newton.hpp"

namespace {

using catena::Interval;
using B3 = catena::Box<Interval, 3>;

// Univariate factors embedded in 3 variables: prod_j (y_k - r_kj) = 0 with y = A x, A invertible.
// 3 x 2 x 3 = 18 zeros, x = A^-1 y.
struct Factors {
  static constexpr int M = 3, N = 3;
  std::array<std::vector<double>, 3> roots{{{-1.0, 0.5, 2.0}, {-0.7, 1.3}, {0.2, -1.1, 1.7}}};
  double a[3][3] = {{1.0, 0.25, 0.0}, {0.0, 1.0, 0.25}, {0.25, 0.0, 1.0}};
  template <class T>
  void operator()(const std::array<T, 3>& x, std::array<T, 3>& f) const {
    for (int k = 0; k < 3; ++k) {
      const T y = a[k][0] * x[0] + a[k][1] * x[1] + a[k][2] * x[2];
      T p = T(1.0);
      for (double r : roots[k]) p = p * (y - r);
      f[k] = p;
    }
  }
  std::vector<std::array<double, 3>> zeros() const {
    Eigen::Matrix3d A;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) A(i, j) = a[i][j];
    std::vector<std::array<double, 3>> z;
    for (double r0 : roots[0])
      for (double r1 : roots[1])
        for (double r2 : roots[2]) {
          const Eigen::Vector3d x = A.lu().solve(Eigen::Vector3d(r0, r1, r2));
          z.push_back({x(0), x(1), x(2)});
        }
    return z;
  }
};

// x^2 + y^2 = 5, x y = 2: the four zeros (1, 2), (2, 1), (-1, -2), (-2, -1).
struct Hyperbola {
  static constexpr int M = 2, N = 2;
  template <class T>
  void operator()(const std::array<T, 2>& x, std::array<T, 2>& f) const {
    using std::exp;
    f[0] = x[0] * x[0] + x[1] * x[1] - 5.0;
    f[1] = x[0] * x[1] - 2.0;
  }
};

template <std::size_t N>
int count_containing(const std::vector<std::array<Interval, N>>& boxes, const std::array<double, N>& z) {
  int c = 0;
  for (const auto& b : boxes) {
    bool in = true;
    for (std::size_t k = 0; k < N; ++k) in = in && catena::contains(b[k], z[k]);
    c += in;
  }
  return c;
}

template <std::size_t N>
void expect_disjoint(const std::vector<std::array<Interval, N>>& boxes) {
  for (std::size_t i = 0; i < boxes.size(); ++i)
    for (std::size_t j = i + 1; j < boxes.size(); ++j)
      EXPECT_FALSE(catena::overlap(boxes[i], boxes[j])) << i << " " << j;
}

class Configs : public ::testing::TestWithParam<std::pair<bool, bool>> {};

TEST_P(Configs, FindsEveryZeroOfEmbeddedFactorsOnceEach) {
  const Factors sys;
  const B3 X0{Interval(-5, 5), Interval(-5, 5), Interval(-5, 5)};
  catena::SolveOptions opt;
  opt.hc4 = GetParam().first;
  opt.smear = GetParam().second;
  const auto r = catena::solve_all(sys, X0, opt);
  EXPECT_EQ(r.certified.size(), 18u);
  EXPECT_TRUE(r.undecided.empty());
  for (const auto& z : sys.zeros()) EXPECT_EQ(count_containing(r.certified, z), 1);
  expect_disjoint(r.certified);
  EXPECT_GT(r.boxes, 18);
}

INSTANTIATE_TEST_SUITE_P(HC4AndSmear, Configs,
                         ::testing::Values(std::pair{true, true}, std::pair{true, false},
                                           std::pair{false, true}, std::pair{false, false}));

TEST(BranchAndPrune, FourZerosOfTheHyperbolaSystem) {
  const auto r = catena::solve_all(Hyperbola{}, {Interval(-10, 10), Interval(-10, 10)});
  ASSERT_EQ(r.certified.size(), 4u);
  for (std::array<double, 2> z : {std::array{1.0, 2.0}, {2.0, 1.0}, {-1.0, -2.0}, {-2.0, -1.0}})
    EXPECT_EQ(count_containing(r.certified, z), 1);
}

TEST(BranchAndPrune, OutputDoesNotDependOnTheThreadCount) {
  const Factors sys;
  const B3 X0{Interval(-5, 5), Interval(-5, 5), Interval(-5, 5)};
  catena::SolveOptions one, two;
  one.search.threads = 1;
  two.search.threads = 2;
  const auto a = catena::solve_all(sys, X0, one);
  const auto b = catena::solve_all(sys, X0, two);
  EXPECT_EQ(a.boxes, b.boxes);
  ASSERT_EQ(a.certified.size(), b.certified.size());
  for (std::size_t i = 0; i < a.certified.size(); ++i)
    for (int k = 0; k < 3; ++k) EXPECT_TRUE(a.certified[i][k] == b.certified[i][k]);
}

struct Double {
  static constexpr int M = 2, N = 2;
  template <class T>
  void operator()(const std::array<T, 2>& x, std::array<T, 2>& f) const {
    f[0] = (x[0] - 1.0) * (x[0] - 1.0);
    f[1] = x[1];
  }
};

TEST(BranchAndPrune, DoubleZeroIsReportedUndecidedNotDropped) {
  // (x - 1)^2 = 0, y = 0: the double zero cannot be certified, it must show up as undecided.
  catena::SolveOptions opt;
  opt.min_width = 1e-6;
  const auto r = catena::solve_all(Double{}, {Interval(-3, 3), Interval(-3, 3)}, opt);
  EXPECT_TRUE(r.certified.empty());
  ASSERT_FALSE(r.undecided.empty());
  EXPECT_GE(count_containing(r.undecided, std::array{1.0, 0.0}), 1);
}

TEST(Hc4, NeverLosesAZeroAndEmptiesBoxesWithout) {
  const Factors sys;
  const B3 X0{Interval(-5, 5), Interval(-5, 5), Interval(-5, 5)};
  const catena::Hc4Contractor<Factors> hc4(sys, X0);
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(0.0, 0.5);
  for (const auto& z : sys.zeros())
    for (int t = 0; t < 20; ++t) {
      B3 X;
      for (int k = 0; k < 3; ++k) X[k] = Interval(z[k] - u(gen), z[k] + u(gen));
      ASSERT_NE(hc4(X), catena::Prune::Empty);
      EXPECT_EQ(count_containing(std::vector{X}, z), 1);
    }
  B3 far{Interval(4, 5), Interval(4, 5), Interval(4, 5)};
  EXPECT_EQ(hc4(far), catena::Prune::Empty);
}

}  // namespace
