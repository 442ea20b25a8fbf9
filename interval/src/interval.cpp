#include "catena/interval/interval.hpp"

#include <ostream>

namespace catena {

using rounding::kInf;
using rounding::kMax;

double mid(const Interval& x) {
  if (x.is_empty()) return std::numeric_limits<double>::quiet_NaN();
  const double a = x.lo(), b = x.hi();
  if (a == -kInf && b == kInf) return 0.0;
  // Half-lines: a finite point well inside (2b - 1 does not overflow for b >= -max / 2).
  if (a == -kInf) return b > 0.0 ? 0.0 : b < -kMax / 2 ? b : 2.0 * b - 1.0;
  if (b == kInf) return a < 0.0 ? 0.0 : a > kMax / 2 ? a : 2.0 * a + 1.0;
  const double m = 0.5 * a + 0.5 * b;  // no overflow; may round, clamp back inside X
  return std::clamp(m, a, b);
}

double rad(const Interval& x) {
  if (x.is_empty()) return 0.0;
  const double m = mid(x);
  return std::max(rounding::sub_up(m, x.lo()), rounding::sub_up(x.hi(), m));
}

double width(const Interval& x) {
  if (x.is_empty()) return 0.0;
  return rounding::sub_up(x.hi(), x.lo());
}

Interval hull(const Interval& a, const Interval& b) {
  if (a.is_empty()) return b;
  if (b.is_empty()) return a;
  return {std::min(a.lo(), b.lo()), std::max(a.hi(), b.hi())};
}

Interval intersect(const Interval& a, const Interval& b) {
  const double lo = std::max(a.lo(), b.lo()), hi = std::min(a.hi(), b.hi());
  if (a.is_empty() || b.is_empty() || lo > hi) return Interval::empty();
  return {lo, hi};
}

Interval inflate(const Interval& x, double r, double eps) {
  if (x.is_empty()) return x;
  const double d = rounding::add_up(r, rounding::mul_up(eps, mag(x)));
  return {rounding::sub_down(x.lo(), d), rounding::add_up(x.hi(), d)};
}

std::ostream& operator<<(std::ostream& os, const Interval& x) {
  if (x.is_empty()) return os << "[empty]";
  const auto prec = os.precision(17);
  os << '[' << x.lo() << ", " << x.hi() << ']';
  os.precision(prec);
  return os;
}

}  // namespace catena
