// The four operations, inline: they sit in every inner loop of the solvers.
#pragma once

namespace catena {

namespace detail {
using rounding::lanes::v2d;
// [lo, hi] as the pair (-lo, hi), and back.
inline v2d neg_lo(const Interval& x) { return v2d{-x.lo(), x.hi()}; }
inline Interval from_neg_lo(v2d v) { return {-v[0], v[1]}; }
}  // namespace detail

// Both bounds at once: [lo, hi] is rounded as the pair (-lo, hi), upward (rounding.hpp, lanes).
inline Interval operator+(const Interval& x, const Interval& y) {
  if (x.is_empty() || y.is_empty()) return Interval::empty();
  rounding::lanes::v2d r;
  if (rounding::lanes::add_up(detail::neg_lo(x), detail::neg_lo(y), r)) [[likely]]
    return detail::from_neg_lo(r);
  return {rounding::add_down(x.lo(), y.lo()), rounding::add_up(x.hi(), y.hi())};
}

inline Interval operator-(const Interval& x, const Interval& y) {
  if (x.is_empty() || y.is_empty()) return Interval::empty();
  rounding::lanes::v2d r;
  const rounding::lanes::v2d yn = detail::neg_lo(y);
  if (rounding::lanes::add_up(detail::neg_lo(x), rounding::lanes::v2d{yn[1], yn[0]}, r)) [[likely]]
    return detail::from_neg_lo(r);
  return {rounding::sub_down(x.lo(), y.hi()), rounding::sub_up(x.hi(), y.lo())};
}

namespace detail {
// [down(l1 l2), up(h1 h2)].
inline Interval mul_pair(double l1, double l2, double h1, double h2) {
  rounding::lanes::v2d r;
  if (rounding::lanes::mul_up(rounding::lanes::v2d{-l1, h1}, rounding::lanes::v2d{l2, h2}, r)) [[likely]]
    return detail::from_neg_lo(r);
  return {rounding::mul_down(l1, l2), rounding::mul_up(h1, h2)};
}
}  // namespace detail

inline Interval operator*(const Interval& x, const Interval& y) {
  using namespace rounding;
  if (x.is_empty() || y.is_empty()) return Interval::empty();
  const double a = x.lo(), b = x.hi(), c = y.lo(), d = y.hi();
  using detail::mul_pair;
  if (a >= 0.0) {
    if (c >= 0.0) return mul_pair(a, c, b, d);
    if (d <= 0.0) return mul_pair(b, c, a, d);
    return mul_pair(b, c, b, d);
  }
  if (b <= 0.0) {
    if (c >= 0.0) return mul_pair(a, d, b, c);
    if (d <= 0.0) return mul_pair(b, d, a, c);
    return mul_pair(a, d, a, c);
  }
  // 0 is interior to x.
  if (c >= 0.0) return mul_pair(a, d, b, d);
  if (d <= 0.0) return mul_pair(b, c, a, c);
  return {std::min(mul_down(a, d), mul_down(b, c)), std::max(mul_up(a, c), mul_up(b, d))};
}

inline Interval operator/(const Interval& x, const Interval& y) {
  using namespace rounding;
  if (x.is_empty() || y.is_empty()) return Interval::empty();
  const double a = x.lo(), b = x.hi(), c = y.lo(), d = y.hi();
  if (c == 0.0 && d == 0.0) return Interval::empty();
  if (c > 0.0) {
    if (a >= 0.0) return {div_down(a, d), div_up(b, c)};
    if (b <= 0.0) return {div_down(a, c), div_up(b, d)};
    return {div_down(a, c), div_up(b, c)};
  }
  if (d < 0.0) {
    if (a >= 0.0) return {div_down(b, d), div_up(a, c)};
    if (b <= 0.0) return {div_down(b, c), div_up(a, d)};
    return {div_down(b, d), div_up(a, d)};
  }
  // 0 lies in y: the quotient set is a union of at most two half-lines; return its hull.
  if (a == 0.0 && b == 0.0) return Interval(0.0);
  if (c == 0.0) {  // y = [0, d], d > 0
    if (a >= 0.0) return {div_down(a, d), kInf};
    if (b <= 0.0) return {-kInf, div_up(b, d)};
    return Interval::entire();
  }
  if (d == 0.0) {  // y = [c, 0], c < 0
    if (a >= 0.0) return {-kInf, div_up(a, c)};
    if (b <= 0.0) return {div_down(b, c), kInf};
    return Interval::entire();
  }
  return Interval::entire();
}

}  // namespace catena
