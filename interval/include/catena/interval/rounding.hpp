// Directed rounding of the four operations and sqrt, without touching the FPU rounding mode.
//
// Why error-free transformations rather than fesetround: the mode is per-thread state that
// OpenMP workers, Eigen, Ipopt and libm would all have to agree on, and GCC folds and reorders
// around it unless every caller is compiled with -frounding-math. Here every operation is
// computed once in round-to-nearest and its exact rounding error is recovered (TwoSum for + and -,
// fma for *, / and sqrt). The sign of that error says on which side of the exact result the
// rounded one lies, so the result is corrected by one ulp only when it must be: the bounds are the
// correctly rounded-down / rounded-up results, as with a mode switch, with no shared state.
// Because nothing depends on the mode, constant folding (done by GCC in round-to-nearest) gives
// the same bits as run-time evaluation, at any -O level (tests/interval/test_opt_levels.cpp).
//
// Why it is exact, case by case (round-to-nearest, binary64, gradual underflow):
// - TwoSum: a + b = s + e exactly whenever no intermediate overflows (Knuth; subnormals are no
//   problem, sums are exact there). An intermediate can overflow although s is finite (b - (s - a)
//   with |a|, |b| near max): the overflow then propagates into e as +-inf or NaN (inf - inf), and
//   the tests below step outward unless e is a finite number of the favourable sign.
// - Product: e = fma(a, b, -p) is RN(ab - p). A nonzero RN result has the sign of the exact
//   value, so a nonzero e always gives the right side, even where ab - p is not representable
//   (|p| below 2^-968, kTiny). e == 0 proves exactness only above kTiny; below, if p == 0 the sign
//   of ab is that of a times b, else we step outward unconditionally (one ulp: still a bound).
// - Quotient: r = fma(-q, b, a) = RN(a - qb) and a/b - q = (a - qb)/b: same argument.
// - sqrt: r = fma(-s, s, x) = RN(x - s^2); x - s^2 > 0 iff s < sqrt(x).
// Overflow of finite operands gives +-inf in round-to-nearest; the bound on the finite side is
// then +-max (clamp_down / clamp_up). Products use 0 * inf = 0 (endpoints stand for sets of reals).
//
// Requires IEEE binary64, no -ffast-math, no fp contraction (cmake/CatenaOptions.cmake), and the
// round-to-nearest mode (checked by rounding_self_test()).
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace catena::rounding {

inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr double kMax = std::numeric_limits<double>::max();
// Below this magnitude an error term may be subnormal, hence inexact.
inline constexpr double kTiny = 0x1p-968;

// Next representable double towards +inf / -inf; infinities and NaN map to themselves.
inline double next_up(double x) {
  if (x != x || x == kInf) return x;
  if (x == 0.0) return std::numeric_limits<double>::denorm_min();
  auto bits = std::bit_cast<std::uint64_t>(x);
  bits += (x > 0.0) ? 1 : std::uint64_t(-1);
  return std::bit_cast<double>(bits);
}
inline double next_down(double x) { return -next_up(-x); }

// Steps k ulps outward (used to widen libm results by their documented error).
inline double up_ulps(double x, int k) {
  for (int i = 0; i < k; ++i) x = next_up(x);
  return x;
}
inline double down_ulps(double x, int k) {
  for (int i = 0; i < k; ++i) x = next_down(x);
  return x;
}

// Exact error of s = fl(a + b): a + b = s + e (Knuth's TwoSum, valid without overflow).
inline double two_sum_err(double a, double b, double s) {
  const double bb = s - a;
  return (a - (s - bb)) + (b - bb);
}

// Overflow of finite operands: the nearest result is +-inf, the directed ones may be +-max.
inline double clamp_down(double r) { return r == kInf ? kMax : r; }
inline double clamp_up(double r) { return r == -kInf ? -kMax : r; }

// Step unless the error is a finite number of the favourable sign (see above: an overflowed
// intermediate makes e infinite or NaN).
inline double add_down(double a, double b) {
  const double s = a + b;
  if (!std::isfinite(s)) return std::isfinite(a) && std::isfinite(b) ? clamp_down(s) : s;
  const double e = two_sum_err(a, b, s);
  return (e >= 0.0 && e < kInf) ? s : next_down(s);
}
inline double add_up(double a, double b) {
  const double s = a + b;
  if (!std::isfinite(s)) return std::isfinite(a) && std::isfinite(b) ? clamp_up(s) : s;
  const double e = two_sum_err(a, b, s);
  return (e <= 0.0 && e > -kInf) ? s : next_up(s);
}
inline double sub_down(double a, double b) { return add_down(a, -b); }
inline double sub_up(double a, double b) { return add_up(a, -b); }

// Products with the convention 0 * inf = 0 (interval endpoints stand for sets of reals).
// Below kTiny: the product is positive (> 0) or negative; p == 0 means it underflowed.
inline double tiny_product_down(double a, double b, double p, double e) {
  if (e != 0.0) return e < 0.0 ? next_down(p) : p;
  if (p == 0.0) return (a > 0.0) == (b > 0.0) ? 0.0 : -std::numeric_limits<double>::denorm_min();
  return next_down(p);
}
inline double mul_down(double a, double b) {
  if (a == 0.0 || b == 0.0) return 0.0;
  const double p = a * b;
  if (!std::isfinite(p)) return std::isfinite(a) && std::isfinite(b) ? clamp_down(p) : p;
  const double e = std::fma(a, b, -p);
  if (std::fabs(p) < kTiny) return tiny_product_down(a, b, p, e);
  return e < 0.0 ? next_down(p) : p;
}
inline double mul_up(double a, double b) { return -mul_down(-a, b); }

// Quotients of a by b != 0. a - q b = r exactly (fma), and a / b - q = r / b.
inline double div_down(double a, double b) {
  if (a == 0.0) return 0.0;
  const double q = a / b;
  if (!std::isfinite(q)) return std::isfinite(a) ? clamp_down(q) : q;
  if (std::isinf(b)) return q == 0.0 ? ((a > 0) == (b > 0) ? 0.0 : next_down(0.0)) : q;
  const double r = std::fma(-q, b, a);
  if (r != 0.0) return (r < 0.0) != (b < 0.0) ? next_down(q) : q;  // sign of RN(r) is exact
  if (std::fabs(q) >= kTiny && std::fabs(a) >= kTiny) return q;      // r == 0 is exact
  if (q == 0.0) return (a > 0.0) == (b > 0.0) ? 0.0 : -std::numeric_limits<double>::denorm_min();
  return next_down(q);
}
inline double div_up(double a, double b) { return -div_down(-a, b); }

inline double sqrt_down(double x) {
  if (x <= 0.0) return 0.0;
  const double s = std::sqrt(x);
  if (x == kInf) return kMax;
  const double r = std::fma(-s, s, x);
  if (x < kTiny && r == 0.0) return next_down(s);
  return r < 0.0 ? next_down(s) : s;
}
inline double sqrt_up(double x) {
  if (x <= 0.0) return 0.0;
  const double s = std::sqrt(x);
  if (x == kInf) return kInf;
  const double r = std::fma(-s, s, x);
  if (x < kTiny && r == 0.0) return next_up(s);
  return r > 0.0 ? next_up(s) : s;
}

}  // namespace catena::rounding
