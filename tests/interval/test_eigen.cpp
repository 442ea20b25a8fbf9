// Eigen::Matrix<Interval, ...>: products, sums, determinants and norms enclose the exact results
// for every point matrix inside; mid / rad / hull / mag of vectors and matrices.
#include <gtest/gtest.h>

#include <Eigen/LU>

#include "catena/interval/eigen.hpp"
#include "catena/interval/mpfr_interval.hpp"
#include "reference.hpp"

namespace {

using catena::Interval;
using catena::MpfrInterval;
using namespace catena::test;

template <int R, int C>
catena::IMatrix<R, C> random_box(Draw& d, int rows = R, int cols = C) {
  catena::IMatrix<R, C> m(rows, cols);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) {
      const double c = 20.0 * d.uniform() - 10.0, w = d.integer(0, 3) ? d.uniform() : 0.0;
      m(i, j) = Interval(c - w, c + w);
    }
  return m;
}
template <class M>
Eigen::MatrixXd random_point(Draw& d, const M& box) {
  Eigen::MatrixXd p(box.rows(), box.cols());
  for (int i = 0; i < box.rows(); ++i)
    for (int j = 0; j < box.cols(); ++j) p(i, j) = d.point(box(i, j), Profile{});
  return p;
}
Eigen::Matrix<MpfrInterval, Eigen::Dynamic, Eigen::Dynamic> exact(const Eigen::MatrixXd& m) {
  Eigen::Matrix<MpfrInterval, Eigen::Dynamic, Eigen::Dynamic> r(m.rows(), m.cols());
  for (int i = 0; i < m.rows(); ++i)
    for (int j = 0; j < m.cols(); ++j) r(i, j) = MpfrInterval(m(i, j));
  return r;
}
template <class MI, class MM>
void expect_encloses(const MI& box, const MM& exact_value, const char* what) {
  ASSERT_EQ(box.rows(), exact_value.rows());
  for (int i = 0; i < box.rows(); ++i)
    for (int j = 0; j < box.cols(); ++j)
      ASSERT_TRUE(catena::subset(catena::to_interval(exact_value(i, j)), box(i, j)))
          << what << "(" << i << ", " << j << "): " << exact_value(i, j) << " not in " << box(i, j);
}

TEST(Eigen, ProductsSumsAndDeterminantsEnclosePointResults) {
  Draw draw(test_seed() + 11);
  const MpfrInterval::PrecisionScope bits(256);
  long checked = 0;
  for (int t = 0; t < 300; ++t) {
    const auto a = random_box<3, 3>(draw), b = random_box<3, 3>(draw);
    const catena::IVector<3> v = random_box<3, 1>(draw);
    const catena::IMatrix<3, 3> ab = a * b, s = a + b, d = a - b;
    const catena::IVector<3> av = a * v;
    const Interval det = a.determinant();
    // Dynamic sizes go through Eigen's general product kernel.
    const Eigen::Matrix<Interval, Eigen::Dynamic, Eigen::Dynamic> ad = random_box<Eigen::Dynamic, Eigen::Dynamic>(draw, 12, 9),
                                                               bd = random_box<Eigen::Dynamic, Eigen::Dynamic>(draw, 9, 14);
    const Eigen::Matrix<Interval, Eigen::Dynamic, Eigen::Dynamic> abd = ad * bd;
    for (int p = 0; p < 5; ++p) {
      const auto pa = exact(random_point(draw, a)), pb = exact(random_point(draw, b));
      const auto pv = exact(random_point(draw, v));
      expect_encloses(ab, (pa * pb).eval(), "A*B");
      expect_encloses(s, (pa + pb).eval(), "A+B");
      expect_encloses(d, (pa - pb).eval(), "A-B");
      expect_encloses(av, (pa * pv).eval(), "A*v");
      const MpfrInterval pdet = pa(0, 0) * (pa(1, 1) * pa(2, 2) - pa(1, 2) * pa(2, 1)) -
                                pa(0, 1) * (pa(1, 0) * pa(2, 2) - pa(1, 2) * pa(2, 0)) +
                                pa(0, 2) * (pa(1, 0) * pa(2, 1) - pa(1, 1) * pa(2, 0));
      ASSERT_TRUE(catena::subset(catena::to_interval(pdet), det)) << pdet << " not in " << det;
      const auto pad = exact(random_point(draw, ad)), pbd = exact(random_point(draw, bd));
      expect_encloses(abd, (pad * pbd).eval(), "dynamic A*B");
      // Norms by magnitudes bound the norms of every point matrix.
      MpfrInterval row_max(0.0);
      for (int i = 0; i < 3; ++i) {
        MpfrInterval row(0.0);
        for (int j = 0; j < 3; ++j) row = row + abs(pa(i, j));
        row_max = catena::max(row_max, row);
      }
      EXPECT_LE(row_max.hi_up(), catena::norm_inf_upper(a));
      MpfrInterval sq(0.0);
      for (int i = 0; i < 3; ++i) sq = sq + sqr(pv(i));
      EXPECT_LE(sqrt(sq).hi_up(), catena::norm2_upper(v));
      ASSERT_TRUE(catena::contains(catena::to_interval(sq), 0.0) ||
                  catena::subset(catena::to_interval(sq), v.squaredNorm()));
      checked += 9 * 3 + 3 + 1 + 12 * 14;
    }
  }
  std::cout << "[ cases    ] " << checked << " matrix entries enclosed\n";
  ::testing::Test::RecordProperty("entries_checked", std::to_string(checked));
}

TEST(Eigen, MidRadHullMag) {
  catena::IVector<3> v;
  v << Interval(1, 3), Interval(-2, 2), Interval(-5, -4);
  const Eigen::Vector3d m = catena::mid(v), r = catena::rad(v), g = catena::mag(v);
  EXPECT_EQ(m, Eigen::Vector3d(2, 0, -4.5));
  EXPECT_EQ(r, Eigen::Vector3d(1, 2, 0.5));
  EXPECT_EQ(g, Eigen::Vector3d(3, 2, 5));
  catena::IVector<3> w;
  w << Interval(4), Interval(-1, 1), Interval(0);
  const catena::IVector<3> h = catena::hull(v, w);
  EXPECT_EQ(h(0), Interval(1, 4));
  EXPECT_EQ(h(1), Interval(-2, 2));
  EXPECT_EQ(h(2), Interval(-5, 0));
  EXPECT_TRUE(catena::subset(v, h) && catena::subset(w, h));
  EXPECT_FALSE(catena::subset(h, v));
  EXPECT_TRUE(catena::contains(v, Eigen::Vector3d(2, 0, -4.5)));
  EXPECT_FALSE(catena::contains(v, Eigen::Vector3d(2, 0, 0)));
  catena::IMatrix<2, 2> a;
  a << Interval(1, 2), Interval(-3, 1), Interval(0.5), Interval(-1, -0.5);
  EXPECT_EQ(catena::norm_inf_upper(a), 5.0);
  EXPECT_EQ(catena::mid(a)(0, 1), -1.0);
  EXPECT_EQ(Eigen::NumTraits<Interval>::epsilon(), Interval(std::numeric_limits<double>::epsilon()));
}

}  // namespace
