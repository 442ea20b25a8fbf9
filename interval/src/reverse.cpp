#include "catena/interval/reverse.hpp"

#include <cmath>

namespace catena {

namespace {
using rounding::kInf;

bool narrow(Interval& x, const Interval& by) {
  x = intersect(x, by);
  return !x.is_empty();
}

// x^2 = r-type constraints: x in (R ∪ -R) ∩ X, R >= 0.
bool narrow_symmetric(Interval& x, const Interval& r) {
  x = hull(intersect(x, r), intersect(x, -r));
  return !x.is_empty();
}

template <bool Up>
double pow_bound(double x, int n) {  // x >= 0
  double r = 1.0, b = x;
  for (unsigned m = unsigned(n);;) {
    if (m & 1u) r = Up ? rounding::mul_up(r, b) : rounding::mul_down(r, b);
    m >>= 1;
    if (m == 0) return r;
    b = Up ? rounding::mul_up(b, b) : rounding::mul_down(b, b);
  }
}

// The largest checked r with r^n <= v (down) / smallest with r^n >= v (up), v >= 0.
double root_down(double v, int n) {
  if (v == 0.0) return 0.0;
  double r = std::pow(v, 1.0 / n);
  for (double step = 0x1p-52;; step *= 2.0) {
    if (pow_bound<true>(r, n) <= v) return r;
    r = rounding::mul_down(r, 1.0 - std::min(step, 0.5));
    if (r < 0x1p-1074 * 4) return 0.0;
  }
}
double root_up(double v, int n) {
  if (v == 0.0) return 0.0;
  if (v == kInf) return kInf;
  double r = std::max(std::pow(v, 1.0 / n), 0x1p-1074);
  for (double step = 0x1p-52;; step *= 2.0) {
    if (pow_bound<false>(r, n) >= v) return r;
    r = rounding::mul_up(r, 1.0 + std::min(step, 1.0));
    if (r == kInf) return kInf;
  }
}

// Hull of the pieces A + 2 k pi (k integer) that meet X; A within [c - pi, c + pi].
// false: too many periods (no contraction).
bool periodic_hull(const Interval& x, const Interval& a, double c, Interval& out) {
  const double two_pi = 2.0 * kPiLo;
  if (!x.is_bounded() || x.hi() - x.lo() > 8.0 * two_pi) return false;
  const double kmin = std::floor((x.lo() - c) / two_pi) - 1.0;
  const double kmax = std::ceil((x.hi() - c) / two_pi) + 1.0;
  out = Interval::empty();
  const Interval tp = Interval(2.0) * pi_enclosure();
  for (double k = kmin; k <= kmax; k += 1.0) out = hull(out, intersect(x, a + Interval(k) * tp));
  return true;
}
}  // namespace

Interval nth_root(const Interval& x, int n) {
  const Interval d = intersect(x, Interval(0.0, kInf));
  if (d.is_empty() || n == 1) return d;
  return {root_down(d.lo(), n), root_up(d.hi(), n)};
}

bool bwd_add(const Interval& z, Interval& x, Interval& y) {
  return narrow(x, z - y) && narrow(y, z - x);
}

bool bwd_sub(const Interval& z, Interval& x, Interval& y) {
  return narrow(x, z + y) && narrow(y, x - z);
}

// x = z / y where y != 0; y = 0 forces z = 0 and leaves x free.
bool bwd_mul(const Interval& z, Interval& x, Interval& y) {
  if (z.is_empty()) {
    x = y = Interval::empty();
    return false;
  }
  if (!(contains(z, 0.0) && contains(y, 0.0)) && !narrow(x, z / y)) return false;
  if (!(contains(z, 0.0) && contains(x, 0.0)) && !narrow(y, z / x)) return false;
  return !x.is_empty() && !y.is_empty();
}

// x = z y; y = x / z where z != 0 (z = 0 forces x = 0 and leaves y free).
bool bwd_div(const Interval& z, Interval& x, Interval& y) {
  if (!narrow(x, z * y)) return false;
  if (!(contains(z, 0.0) && contains(x, 0.0)) && !narrow(y, x / z)) return false;
  if (y == Interval(0.0)) y = Interval::empty();  // division by 0 is undefined
  return !y.is_empty();
}

bool bwd_neg(const Interval& z, Interval& x) { return narrow(x, -z); }

bool bwd_abs(const Interval& z, Interval& x) {
  return narrow_symmetric(x, intersect(z, Interval(0.0, kInf)));
}

bool bwd_sqr(const Interval& z, Interval& x) { return narrow_symmetric(x, sqrt(z)); }

bool bwd_pow(const Interval& z, Interval& x, int n) {
  if (n == 0) {
    if (!contains(z, 1.0)) x = Interval::empty();
    return !x.is_empty();
  }
  Interval w = z;
  if (n < 0) {  // z = 1 / x^m, and x^m = 1 / z (z is never 0)
    w = Interval(1.0) / z;
    if (n == std::numeric_limits<int>::min()) return !x.is_empty();  // no contraction
    n = -n;
  }
  if (n % 2 == 0) return narrow_symmetric(x, nth_root(w, n));
  const Interval pos = nth_root(w, n), neg = -nth_root(-w, n);
  return narrow(x, hull(pos, neg));
}

bool bwd_sqrt(const Interval& z, Interval& x) {
  return narrow(x, Interval(0.0, kInf)) && narrow(x, sqr(intersect(z, Interval(0.0, kInf))));
}

bool bwd_exp(const Interval& z, Interval& x) { return narrow(x, log(z)); }
bool bwd_expm1(const Interval& z, Interval& x) { return narrow(x, log1p(z)); }
bool bwd_log(const Interval& z, Interval& x) { return narrow(x, exp(z)); }
bool bwd_log1p(const Interval& z, Interval& x) { return narrow(x, expm1(z)); }
bool bwd_sinh(const Interval& z, Interval& x) { return narrow(x, asinh(z)); }
bool bwd_cosh(const Interval& z, Interval& x) { return narrow_symmetric(x, acosh(z)); }
bool bwd_tanh(const Interval& z, Interval& x) { return narrow(x, atanh(z)); }
bool bwd_asinh(const Interval& z, Interval& x) { return narrow(x, sinh(z)); }

bool bwd_atan(const Interval& z, Interval& x) {
  const Interval t = intersect(z, Interval(-kHalfPiHi, kHalfPiHi));
  if (t.is_empty()) return narrow(x, t);
  // tan is increasing on (-pi/2, pi/2); an end at or beyond +-kHalfPiLo may be +-pi/2 itself.
  const double lo = t.lo() > -kHalfPiLo ? tan(Interval(t.lo())).lo() : -kInf;
  const double hi = t.hi() < kHalfPiLo ? tan(Interval(t.hi())).hi() : kInf;
  return narrow(x, Interval(lo, hi));
}

// sin x = z: x in asin(Z) + 2 k pi or pi - asin(Z) + 2 k pi.
bool bwd_sin(const Interval& z, Interval& x) {
  const Interval zz = intersect(z, Interval(-1.0, 1.0));
  if (!narrow(x, zz.is_empty() ? zz : Interval::entire())) return false;
  if (zz.lo() <= -1.0 && zz.hi() >= 1.0) return true;
  const Interval a = asin(zz), b = pi_enclosure() - a;
  Interval ha, hb;
  if (!periodic_hull(x, a, 0.0, ha) || !periodic_hull(x, b, kPiLo, hb)) return true;
  return narrow(x, hull(ha, hb));
}

// cos x = z: x in +-acos(Z) + 2 k pi.
bool bwd_cos(const Interval& z, Interval& x) {
  const Interval zz = intersect(z, Interval(-1.0, 1.0));
  if (!narrow(x, zz.is_empty() ? zz : Interval::entire())) return false;
  if (zz.lo() <= -1.0 && zz.hi() >= 1.0) return true;
  const Interval a = acos(zz);
  Interval ha, hb;
  if (!periodic_hull(x, a, 0.0, ha) || !periodic_hull(x, -a, 0.0, hb)) return true;
  return narrow(x, hull(ha, hb));
}

// Only the quadrant constraints: the sign of y from z's sign, the sign of x from |z| vs pi/2.
bool bwd_atan2(const Interval& z, Interval& y, Interval& x) {
  const Interval t = intersect(z, Interval(-kPiHi, kPiHi));
  if (t.is_empty()) {
    x = y = Interval::empty();
    return false;
  }
  if (t.lo() >= 0.0 && !narrow(y, Interval(0.0, kInf))) return false;
  if (t.hi() <= 0.0 && !narrow(y, Interval(-kInf, 0.0))) return false;
  if (t.lo() >= -kHalfPiLo && t.hi() <= kHalfPiLo && !narrow(x, Interval(0.0, kInf))) return false;
  if ((t.lo() >= kHalfPiHi || t.hi() <= -kHalfPiHi) && !narrow(x, Interval(-kInf, 0.0)))
    return false;
  return true;
}

bool bwd_min(const Interval& z, Interval& x, Interval& y) {
  if (z.is_empty()) {
    x = y = Interval::empty();
    return false;
  }
  const Interval above(z.lo(), kInf);
  if (!narrow(x, above) || !narrow(y, above)) return false;
  if (y.lo() > z.hi() && !narrow(x, z)) return false;  // then min = x
  if (x.lo() > z.hi() && !narrow(y, z)) return false;
  return true;
}

bool bwd_max(const Interval& z, Interval& x, Interval& y) {
  if (z.is_empty()) {
    x = y = Interval::empty();
    return false;
  }
  const Interval below(-kInf, z.hi());
  if (!narrow(x, below) || !narrow(y, below)) return false;
  if (y.hi() < z.lo() && !narrow(x, z)) return false;
  if (x.hi() < z.lo() && !narrow(y, z)) return false;
  return true;
}

}  // namespace catena
