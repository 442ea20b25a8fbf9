// Eigen integration: Eigen::Matrix<Interval, ...> with interval products and sums, and the
// mid / rad / hull of interval vectors and matrices.
#pragma once

#include <Eigen/Core>
#include <type_traits>

#include "catena/interval/interval.hpp"

namespace Eigen {
template <>
struct NumTraits<catena::Interval> : GenericNumTraits<catena::Interval> {
  using Real = catena::Interval;
  using NonInteger = catena::Interval;
  using Literal = catena::Interval;
  using Nested = catena::Interval;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 0,
    ReadCost = 2,
    AddCost = 8,
    MulCost = 16
  };
  static inline Real epsilon() { return Real(std::numeric_limits<double>::epsilon()); }
  static inline Real dummy_precision() { return Real(1e-12); }
  static inline Real highest() { return Real(std::numeric_limits<double>::max()); }
  static inline Real lowest() { return Real(std::numeric_limits<double>::lowest()); }
  static inline int digits10() { return 15; }
};
}  // namespace Eigen

namespace catena {

template <int R, int C>
using IMatrix = Eigen::Matrix<Interval, R, C>;
template <int R>
using IVector = Eigen::Matrix<Interval, R, 1>;

template <class Derived>
auto mid(const Eigen::MatrixBase<Derived>& m) {
  return m.unaryExpr([](const Interval& x) { return mid(x); }).eval();
}
template <class Derived>
auto rad(const Eigen::MatrixBase<Derived>& m) {
  return m.unaryExpr([](const Interval& x) { return rad(x); }).eval();
}
// Magnitudes |X| entrywise, as doubles.
template <class Derived>
auto mag(const Eigen::MatrixBase<Derived>& m) {
  return m.unaryExpr([](const Interval& x) { return mag(x); }).eval();
}
template <class D1, class D2>
auto hull(const Eigen::MatrixBase<D1>& a, const Eigen::MatrixBase<D2>& b) {
  return a.binaryExpr(b, [](const Interval& x, const Interval& y) { return hull(x, y); }).eval();
}
// Entrywise containment: every entry of b (or the point p) lies in the entry of a.
template <class D1, class D2>
bool subset(const Eigen::MatrixBase<D1>& b, const Eigen::MatrixBase<D2>& a) {
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    for (Eigen::Index j = 0; j < a.cols(); ++j)
      if (!subset(b(i, j), a(i, j))) return false;
  return true;
}
template <class D1, class D2>
  requires std::is_same_v<typename D2::Scalar, double>
bool contains(const Eigen::MatrixBase<D1>& a, const Eigen::MatrixBase<D2>& p) {
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    for (Eigen::Index j = 0; j < a.cols(); ++j)
      if (!contains(a(i, j), p(i, j))) return false;
  return true;
}
// An upper bound of the Euclidean norm of an interval vector (or Frobenius norm of a matrix).
template <class Derived>
double norm2_upper(const Eigen::MatrixBase<Derived>& m) {
  double s = 0.0;
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) {
      const double a = mag(m(i, j));
      s = rounding::add_up(s, rounding::mul_up(a, a));
    }
  return rounding::sqrt_up(s);
}
// An upper bound of the infinity norm of an interval matrix (max row sum of magnitudes).
template <class Derived>
double norm_inf_upper(const Eigen::MatrixBase<Derived>& m) {
  double best = 0.0;
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    double s = 0.0;
    for (Eigen::Index j = 0; j < m.cols(); ++j) s = rounding::add_up(s, mag(m(i, j)));
    best = std::max(best, s);
  }
  return best;
}

}  // namespace catena
