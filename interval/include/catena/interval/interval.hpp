// Closed real intervals [lo, hi] over binary64 with outward rounding.
//
// A value of type Interval stands for a set of reals: every operation returns an interval that
// contains f(x) for every x of its arguments (the inclusion property). Unbounded intervals use
// +-inf endpoints (never attained: [1, inf] is the half-line x >= 1); the empty set is its own
// value (is_empty(), any lo > hi), and every operation on an empty argument returns empty. No
// operation returns NaN endpoints, nor [inf, inf] / [-inf, -inf] (which are not sets of reals).
// Conventions in interval/README.md.
#pragma once

#include <algorithm>
#include <cmath>
#include <iosfwd>
#include <limits>
#include <type_traits>

#include "catena/interval/rounding.hpp"

namespace catena {

class Interval {
 public:
  // A point interval. A double constant in a formula is its own exact value. A non-finite
  // double is no real: +inf becomes [max, inf], -inf [-inf, -max], NaN entire (unknown).
  constexpr Interval() : lo_(0.0), hi_(0.0) {}
  constexpr Interval(double x)  // NOLINT: implicit, as a scalar must be
      : lo_(x == rounding::kInf ? rounding::kMax : x != x ? -rounding::kInf : x),
        hi_(x == -rounding::kInf ? -rounding::kMax : x != x ? rounding::kInf : x) {}
  // [lo, hi] as given (lo > hi is the empty set); the caller keeps lo < inf and hi > -inf.
  constexpr Interval(double lo, double hi) : lo_(lo), hi_(hi) {}
  template <class I>
    requires std::is_integral_v<I>
  constexpr Interval(I x) : lo_(double(x)), hi_(double(x)) {}  // NOLINT: exact for |x| < 2^53

  static constexpr Interval empty() { return {rounding::kInf, -rounding::kInf}; }
  static constexpr Interval entire() { return {-rounding::kInf, rounding::kInf}; }
  // The hull of two doubles in any order; NaN gives entire (nothing is known).
  static Interval hull(double a, double b) {
    if (a != a || b != b) return entire();
    if (b < a) std::swap(a, b);
    return {a == rounding::kInf ? rounding::kMax : a, b == -rounding::kInf ? -rounding::kMax : b};
  }

  constexpr double lo() const { return lo_; }
  constexpr double hi() const { return hi_; }
  constexpr double lower() const { return lo_; }
  constexpr double upper() const { return hi_; }
  constexpr bool is_empty() const { return !(lo_ <= hi_); }
  constexpr bool is_point() const { return lo_ == hi_; }
  bool is_bounded() const { return std::isfinite(lo_) && std::isfinite(hi_); }

  Interval& operator+=(const Interval& y);
  Interval& operator-=(const Interval& y);
  Interval& operator*=(const Interval& y);
  Interval& operator/=(const Interval& y);

 private:
  double lo_, hi_;
};

// ---- set queries ---------------------------------------------------------------------------
// mid: a double inside X (finite for any non-empty X); rad: an upper bound of max |x - mid|.
double mid(const Interval& x);
double rad(const Interval& x);
double width(const Interval& x);                 // rounded up
inline double mag(const Interval& x) { return x.is_empty() ? 0.0 : std::max(-x.lo(), x.hi()); }
inline double mig(const Interval& x) {
  if (x.is_empty()) return 0.0;
  if (x.lo() > 0.0) return x.lo();
  if (x.hi() < 0.0) return -x.hi();
  return 0.0;
}
inline bool contains(const Interval& x, double v) { return x.lo() <= v && v <= x.hi(); }
inline bool subset(const Interval& a, const Interval& b) {   // a within b
  return a.is_empty() || (b.lo() <= a.lo() && a.hi() <= b.hi());
}
// a lies in the interior of b (unbounded ends of b count as interior).
inline bool interior(const Interval& a, const Interval& b) {
  if (a.is_empty()) return true;
  const bool lo_ok = b.lo() < a.lo() || b.lo() == -rounding::kInf;
  const bool hi_ok = a.hi() < b.hi() || b.hi() == rounding::kInf;
  return lo_ok && hi_ok;
}
inline bool disjoint(const Interval& a, const Interval& b) {
  return a.is_empty() || b.is_empty() || a.hi() < b.lo() || b.hi() < a.lo();
}
inline bool certainly_positive(const Interval& x) { return !x.is_empty() && x.lo() > 0.0; }
inline bool certainly_negative(const Interval& x) { return !x.is_empty() && x.hi() < 0.0; }
inline bool operator==(const Interval& a, const Interval& b) {
  return (a.is_empty() && b.is_empty()) || (a.lo() == b.lo() && a.hi() == b.hi());
}

Interval hull(const Interval& a, const Interval& b);
Interval intersect(const Interval& a, const Interval& b);
// Widens by r (rounded outward) on both sides, and by a relative factor eps of the magnitude.
Interval inflate(const Interval& x, double r, double eps = 0.0);

// ---- arithmetic ----------------------------------------------------------------------------
inline Interval operator+(const Interval& x) { return x; }
inline Interval operator-(const Interval& x) { return x.is_empty() ? x : Interval(-x.hi(), -x.lo()); }
Interval operator+(const Interval& x, const Interval& y);
Interval operator-(const Interval& x, const Interval& y);
Interval operator*(const Interval& x, const Interval& y);
// Division by an interval that contains 0 returns the hull of the quotient set (possibly entire);
// division by [0, 0] is empty.
Interval operator/(const Interval& x, const Interval& y);

inline Interval& Interval::operator+=(const Interval& y) { return *this = *this + y; }
inline Interval& Interval::operator-=(const Interval& y) { return *this = *this - y; }
inline Interval& Interval::operator*=(const Interval& y) { return *this = *this * y; }
inline Interval& Interval::operator/=(const Interval& y) { return *this = *this / y; }

std::ostream& operator<<(std::ostream& os, const Interval& x);

// The double that templated code uses to choose between equivalent formulas (never for proofs).
inline double selector_value(const Interval& x) { return mid(x); }
inline double selector_value(double x) { return x; }
inline double sqr(double x) { return x * x; }

}  // namespace catena

#include "catena/interval/interval_inline.hpp"
#include "catena/interval/elementary.hpp"
