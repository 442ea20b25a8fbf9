#include <cmath>

#include "catena/interval/interval.hpp"

namespace catena {

namespace {
using rounding::down_ulps;
using rounding::kInf;
using rounding::up_ulps;

// Error margins of glibc's libm, in ulps, with a safety factor (see interval/README.md).
constexpr int kUlpExp = 3, kUlpLog = 3, kUlpHyp = 4, kUlpAtan = 3, kUlpTrig = 3;

// An increasing function f evaluated at both ends, widened by k ulps.
template <class F>
Interval increasing(const Interval& x, F f, int k) {
  if (x.is_empty()) return x;
  return {down_ulps(f(x.lo()), k), up_ulps(f(x.hi()), k)};
}

double pow_up_pos(double x, int n) {  // x >= 0, n >= 1
  double r = x;
  for (int i = 1; i < n; ++i) r = rounding::mul_up(r, x);
  return r;
}
double pow_down_pos(double x, int n) {
  double r = x;
  for (int i = 1; i < n; ++i) r = rounding::mul_down(r, x);
  return r;
}
}  // namespace

Interval sqr(const Interval& x) {
  if (x.is_empty()) return x;
  const double m = mig(x), M = mag(x);
  return {rounding::mul_down(m, m), rounding::mul_up(M, M)};
}

Interval sqrt(const Interval& x) {
  const Interval d = intersect(x, Interval(0.0, kInf));
  if (d.is_empty()) return d;
  return {rounding::sqrt_down(d.lo()), rounding::sqrt_up(d.hi())};
}

Interval pow(const Interval& x, int n) {
  if (x.is_empty()) return x;
  if (n == 0) return Interval(1.0);
  if (n < 0) return Interval(1.0) / pow(x, -n);
  if (n % 2 == 0) {
    const double m = mig(x), M = mag(x);
    return {pow_down_pos(m, n), pow_up_pos(M, n)};
  }
  auto down = [n](double v) { return v >= 0 ? pow_down_pos(v, n) : -pow_up_pos(-v, n); };
  auto up = [n](double v) { return v >= 0 ? pow_up_pos(v, n) : -pow_down_pos(-v, n); };
  return {down(x.lo()), up(x.hi())};
}

Interval abs(const Interval& x) {
  if (x.is_empty()) return x;
  return {mig(x), mag(x)};
}

Interval min(const Interval& x, const Interval& y) {
  if (x.is_empty() || y.is_empty()) return Interval::empty();
  return {std::min(x.lo(), y.lo()), std::min(x.hi(), y.hi())};
}

Interval max(const Interval& x, const Interval& y) {
  if (x.is_empty() || y.is_empty()) return Interval::empty();
  return {std::max(x.lo(), y.lo()), std::max(x.hi(), y.hi())};
}

Interval exp(const Interval& x) {
  Interval r = increasing(x, [](double v) { return std::exp(v); }, kUlpExp);
  return intersect(r, Interval(0.0, kInf));
}

Interval expm1(const Interval& x) {
  Interval r = increasing(x, [](double v) { return std::expm1(v); }, kUlpExp);
  return intersect(r, Interval(-1.0, kInf));
}

Interval log(const Interval& x) {
  const Interval d = intersect(x, Interval(0.0, kInf));
  if (d.is_empty() || d.hi() == 0.0) return Interval::empty();
  return increasing(d, [](double v) { return std::log(v); }, kUlpLog);
}

Interval log1p(const Interval& x) {
  const Interval d = intersect(x, Interval(-1.0, kInf));
  if (d.is_empty() || d.hi() == -1.0) return Interval::empty();
  return increasing(d, [](double v) { return std::log1p(v); }, kUlpLog);
}

Interval sinh(const Interval& x) {
  return increasing(x, [](double v) { return std::sinh(v); }, kUlpHyp);
}

Interval cosh(const Interval& x) {
  if (x.is_empty()) return x;
  const double lo = down_ulps(std::cosh(mig(x)), kUlpHyp);
  return {std::max(1.0, lo), up_ulps(std::cosh(mag(x)), kUlpHyp)};
}

Interval tanh(const Interval& x) {
  return intersect(increasing(x, [](double v) { return std::tanh(v); }, kUlpHyp),
                   Interval(-1.0, 1.0));
}

Interval asinh(const Interval& x) {
  return increasing(x, [](double v) { return std::asinh(v); }, kUlpHyp);
}

Interval atan(const Interval& x) {
  // |atan| < pi/2 < 1.5707963267948968 (the double above pi/2).
  return intersect(increasing(x, [](double v) { return std::atan(v); }, kUlpAtan),
                   Interval(-1.5707963267948968, 1.5707963267948968));
}

// Provisional enclosures: valid, not tight. To be replaced by range-reduced versions.
Interval atan2(const Interval& y, const Interval& x) {
  if (x.is_empty() || y.is_empty()) return Interval::empty();
  return {-3.1415926535897936, 3.1415926535897936};
}
Interval sin(const Interval& x) {
  if (x.is_empty()) return x;
  return {-1.0, 1.0};
}
Interval cos(const Interval& x) {
  if (x.is_empty()) return x;
  return {-1.0, 1.0};
}

}  // namespace catena
