#include <cmath>

#include "catena/interval/interval.hpp"

namespace catena {

namespace {
using rounding::down_ulps;
using rounding::kInf;
using rounding::up_ulps;

// An increasing function f evaluated at both ends, widened by k ulps.
template <class F>
Interval increasing(const Interval& x, F f, int k) {
  if (x.is_empty()) return x;
  return {down_ulps(f(x.lo()), k), up_ulps(f(x.hi()), k)};
}

// Functions with the sign of their argument (f(0) = 0): keeps 0 and the sign of the bounds,
// which the ulp widening would otherwise lose for tiny arguments.
Interval keep_sign(const Interval& r, const Interval& x) {
  if (r.is_empty()) return r;
  double lo = r.lo(), hi = r.hi();
  if (x.lo() >= 0.0) lo = std::max(lo, 0.0);
  if (x.hi() <= 0.0) hi = std::min(hi, 0.0);
  return {lo, hi};
}

// x^n for x >= 0, n >= 1, by squaring: every partial product is a non-negative bound of a
// non-negative quantity, and directed multiplication is monotone there.
template <bool Up>
double pow_pos(double x, unsigned n) {
  double r = 1.0, b = x;
  for (;;) {
    if (n & 1u) r = Up ? rounding::mul_up(r, b) : rounding::mul_down(r, b);
    n >>= 1;
    if (n == 0) return r;
    b = Up ? rounding::mul_up(b, b) : rounding::mul_down(b, b);
  }
}

// Q must enclose X / (pi/2), bounded, with width < 4. Can X hold a point (pi/2) j, j = m mod 4?
bool may_hit(const Interval& q, int m) {
  const double j = std::ceil(q.lo());  // exact: |q| < 2^50
  double r = std::fmod(j - m, 4.0);
  if (r < 0.0) r += 4.0;
  return (r == 0.0 ? j : j + (4.0 - r)) <= q.hi();
}

// sin or cos: f is the libm function, max_class / min_class the residues mod 4 of the multiples
// of pi/2 where f is 1 / -1. Between such points f is monotone, so its extrema over X are at the
// endpoints unless X may hold one of them; the pi enclosure makes "may" rigorous.
template <class F>
Interval periodic(const Interval& x, F f, int k, int max_class, int min_class) {
  if (x.is_empty()) return x;
  const Interval whole(-1.0, 1.0);
  if (!(std::fabs(x.lo()) <= 0x1p50 && std::fabs(x.hi()) <= 0x1p50)) return whole;
  const Interval q = x / Interval(kHalfPiLo, kHalfPiHi);
  if (q.hi() - q.lo() >= 4.0) return whole;
  const double fa = f(x.lo()), fb = f(x.hi());
  const double hi = may_hit(q, max_class) ? 1.0 : up_ulps(std::max(fa, fb), k);
  const double lo = may_hit(q, min_class) ? -1.0 : down_ulps(std::min(fa, fb), k);
  return intersect(Interval(lo, hi), whole);
}
}  // namespace

Interval pi_enclosure() { return {kPiLo, kPiHi}; }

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

// x^n for n < 0 as (1/x)^|n| when 0 is not in X: x^|n| would overflow where x^n does not.
static Interval pow_negative(const Interval& x, int n) {
  const unsigned m = 0u - unsigned(n);
  const Interval r = Interval(1.0) / x;
  if (m % 2 == 0) return {pow_pos<false>(mig(r), m), pow_pos<true>(mag(r), m)};
  auto down = [m](double v) { return v >= 0 ? pow_pos<false>(v, m) : -pow_pos<true>(-v, m); };
  auto up = [m](double v) { return v >= 0 ? pow_pos<true>(v, m) : -pow_pos<false>(-v, m); };
  return {down(r.lo()), up(r.hi())};
}

Interval pow(const Interval& x, int n) {
  if (x.is_empty()) return x;
  if (n == 0) return Interval(1.0);
  if (n < 0 && !contains(x, 0.0)) return pow_negative(x, n);
  const unsigned m = n < 0 ? 0u - unsigned(n) : unsigned(n);  // no overflow for INT_MIN
  Interval p;
  if (m % 2 == 0) {
    p = {pow_pos<false>(mig(x), m), pow_pos<true>(mag(x), m)};
  } else {
    auto down = [m](double v) { return v >= 0 ? pow_pos<false>(v, m) : -pow_pos<true>(-v, m); };
    auto up = [m](double v) { return v >= 0 ? pow_pos<true>(v, m) : -pow_pos<false>(-v, m); };
    p = {down(x.lo()), up(x.hi())};
  }
  return n < 0 ? Interval(1.0) / p : p;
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
  Interval r = increasing(x, [](double v) { return std::exp(v); }, libm_ulps::exp);
  return intersect(r, Interval(0.0, kInf));
}

Interval expm1(const Interval& x) {
  Interval r = increasing(x, [](double v) { return std::expm1(v); }, libm_ulps::expm1);
  return keep_sign(intersect(r, Interval(-1.0, kInf)), x);
}

Interval log(const Interval& x) {
  const Interval d = intersect(x, Interval(0.0, kInf));
  if (d.is_empty() || d.hi() == 0.0) return Interval::empty();
  return increasing(d, [](double v) { return std::log(v); }, libm_ulps::log);
}

Interval log1p(const Interval& x) {
  const Interval d = intersect(x, Interval(-1.0, kInf));
  if (d.is_empty() || d.hi() == -1.0) return Interval::empty();
  return keep_sign(increasing(d, [](double v) { return std::log1p(v); }, libm_ulps::log1p), d);
}

// glibc's sinh is computed from expm1 near 0, never as a difference of exponentials.
Interval sinh(const Interval& x) {
  return keep_sign(increasing(x, [](double v) { return std::sinh(v); }, libm_ulps::sinh), x);
}

Interval cosh(const Interval& x) {
  if (x.is_empty()) return x;
  const double lo = down_ulps(std::cosh(mig(x)), libm_ulps::cosh);
  return {std::max(1.0, lo), up_ulps(std::cosh(mag(x)), libm_ulps::cosh)};
}

Interval tanh(const Interval& x) {
  return keep_sign(intersect(increasing(x, [](double v) { return std::tanh(v); }, libm_ulps::tanh),
                             Interval(-1.0, 1.0)),
                   x);
}

Interval asinh(const Interval& x) {
  return keep_sign(increasing(x, [](double v) { return std::asinh(v); }, libm_ulps::asinh), x);
}

Interval acosh(const Interval& x) {
  const Interval d = intersect(x, Interval(1.0, kInf));
  if (d.is_empty()) return d;
  return intersect(increasing(d, [](double v) { return std::acosh(v); }, libm_ulps::acosh),
                   Interval(0.0, kInf));
}

Interval atanh(const Interval& x) {
  const Interval d = intersect(x, Interval(-1.0, 1.0));
  if (d.is_empty() || d.lo() == 1.0 || d.hi() == -1.0) return Interval::empty();  // poles only
  auto f = [](double v) { return v == 1.0 ? kInf : v == -1.0 ? -kInf : std::atanh(v); };
  return keep_sign(increasing(d, f, libm_ulps::atanh), d);
}

Interval atan(const Interval& x) {
  return keep_sign(intersect(increasing(x, [](double v) { return std::atan(v); }, libm_ulps::atan),
                             Interval(-kHalfPiHi, kHalfPiHi)),
                   x);
}

Interval asin(const Interval& x) {
  const Interval d = intersect(x, Interval(-1.0, 1.0));
  if (d.is_empty()) return d;
  return keep_sign(intersect(increasing(d, [](double v) { return std::asin(v); }, libm_ulps::asin),
                             Interval(-kHalfPiHi, kHalfPiHi)),
                   d);
}

Interval acos(const Interval& x) {
  const Interval d = intersect(x, Interval(-1.0, 1.0));
  if (d.is_empty()) return d;
  // Decreasing.
  return intersect(Interval(down_ulps(std::acos(d.hi()), libm_ulps::acos),
                            up_ulps(std::acos(d.lo()), libm_ulps::acos)),
                   Interval(0.0, kPiHi));
}

Interval tan(const Interval& x) {
  if (x.is_empty()) return x;
  // tan is increasing on (-pi/2, pi/2) and kHalfPiLo < pi/2: both ends must be strictly inside.
  if (!(x.lo() > -kHalfPiLo && x.hi() < kHalfPiLo)) return Interval::entire();
  return keep_sign(increasing(x, [](double v) { return std::tan(v); }, libm_ulps::tan), x);
}

Interval sin(const Interval& x) {
  return periodic(x, [](double v) { return std::sin(v); }, libm_ulps::sin, 1, 3);
}

Interval cos(const Interval& x) {
  return periodic(x, [](double v) { return std::cos(v); }, libm_ulps::cos, 0, 2);
}

Interval atan2(const Interval& y, const Interval& x) {
  if (x.is_empty() || y.is_empty()) return Interval::empty();
  const Interval whole(-kPiHi, kPiHi);
  // The box meets the negative x-axis and points below it: the angle jumps from pi to -pi.
  if (x.lo() < 0.0 && y.lo() < 0.0 && y.hi() >= 0.0) return whole;
  // Elsewhere the angle is continuous on the box minus the origin, and its extrema are at
  // corners (the cone of directions of a box is spanned by its corners; corners at infinity
  // give the axis directions). +0.0 turns a -0 endpoint into the real number 0.
  const double xs[2] = {x.lo() + 0.0, x.hi() + 0.0}, ys[2] = {y.lo() + 0.0, y.hi() + 0.0};
  double lo = kInf, hi = -kInf;
  for (double yc : ys)
    for (double xc : xs) {
      if (yc == 0.0 && xc == 0.0) continue;  // the origin has no angle
      const double v = std::atan2(yc, xc);
      lo = std::min(lo, down_ulps(v, libm_ulps::atan2));
      hi = std::max(hi, up_ulps(v, libm_ulps::atan2));
    }
  if (lo > hi) return Interval::empty();  // the box is the origin
  if (y.lo() >= 0.0) lo = std::max(lo, 0.0);
  if (y.hi() <= 0.0 && x.lo() >= 0.0) hi = std::min(hi, 0.0);
  if (y.hi() < 0.0) hi = std::min(hi, 0.0);
  if (x.lo() >= 0.0) {
    lo = std::max(lo, -kHalfPiHi);
    hi = std::min(hi, kHalfPiHi);
  }
  return intersect(Interval(lo, hi), whole);
}

}  // namespace catena
