// The four operations, inline: they sit in every inner loop of the solvers.
#pragma once

namespace catena {

inline Interval operator+(const Interval& x, const Interval& y) {
  if (x.is_empty() || y.is_empty()) return Interval::empty();
  return {rounding::add_down(x.lo(), y.lo()), rounding::add_up(x.hi(), y.hi())};
}

inline Interval operator-(const Interval& x, const Interval& y) {
  if (x.is_empty() || y.is_empty()) return Interval::empty();
  return {rounding::sub_down(x.lo(), y.hi()), rounding::sub_up(x.hi(), y.lo())};
}

inline Interval operator*(const Interval& x, const Interval& y) {
  using namespace rounding;
  if (x.is_empty() || y.is_empty()) return Interval::empty();
  const double a = x.lo(), b = x.hi(), c = y.lo(), d = y.hi();
  if (a >= 0.0) {
    if (c >= 0.0) return {mul_down(a, c), mul_up(b, d)};
    if (d <= 0.0) return {mul_down(b, c), mul_up(a, d)};
    return {mul_down(b, c), mul_up(b, d)};
  }
  if (b <= 0.0) {
    if (c >= 0.0) return {mul_down(a, d), mul_up(b, c)};
    if (d <= 0.0) return {mul_down(b, d), mul_up(a, c)};
    return {mul_down(a, d), mul_up(a, c)};
  }
  // 0 is interior to x.
  if (c >= 0.0) return {mul_down(a, d), mul_up(b, d)};
  if (d <= 0.0) return {mul_down(b, c), mul_up(a, c)};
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
