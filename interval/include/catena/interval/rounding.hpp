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

// The same for finite x, without branches (the hot paths select with these: the side of the
// rounding error is data-dependent, and a mispredicted branch costs more than the whole operation).
inline double next_up_finite(double x) {
  const double y = x + 0.0;  // -0 becomes +0
  const auto i = std::bit_cast<std::uint64_t>(y);
  return std::bit_cast<double>(y >= 0.0 ? i + 1 : i - 1);
}
inline double next_down_finite(double x) { return -next_up_finite(-x); }
// c ? a : b, as a bit blend (no branch).
inline double select(bool c, double a, double b) {
  const std::uint64_t m = -std::uint64_t(c);
  return std::bit_cast<double>((std::bit_cast<std::uint64_t>(a) & m) |
                               (std::bit_cast<std::uint64_t>(b) & ~m));
}

// Steps k ulps outward (used to widen libm results by their documented error). Away from 0,
// subnormals and overflow, k steps are one integer add on the bits; elsewhere, one at a time.
inline double up_ulps(double x, int k) {
  const double ax = std::fabs(x);
  if (ax >= 0x1p-1000 && ax <= 0x1p1000) {
    const auto bits = std::bit_cast<std::int64_t>(x);
    return std::bit_cast<double>(x > 0.0 ? bits + k : bits - k);
  }
  for (int i = 0; i < k; ++i) x = next_up(x);
  return x;
}
inline double down_ulps(double x, int k) { return -up_ulps(-x, k); }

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
  return select((e >= 0.0) & (e < kInf), s, next_down_finite(s));
}
inline double add_up(double a, double b) {
  const double s = a + b;
  if (!std::isfinite(s)) return std::isfinite(a) && std::isfinite(b) ? clamp_up(s) : s;
  const double e = two_sum_err(a, b, s);
  return select((e <= 0.0) & (e > -kInf), s, next_up_finite(s));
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
  return select(e < 0.0, next_down_finite(p), p);
}
inline double mul_up(double a, double b) { return -mul_down(-a, b); }

// Quotients of a by b != 0. a - q b = r exactly (fma), and a / b - q = r / b.
inline double div_down(double a, double b) {
  if (a == 0.0) return 0.0;
  const double q = a / b;
  if (!std::isfinite(q)) return std::isfinite(a) ? clamp_down(q) : q;
  if (std::isinf(b)) return q == 0.0 ? ((a > 0) == (b > 0) ? 0.0 : next_down(0.0)) : q;
  const double r = std::fma(-q, b, a);
  if (std::fabs(q) >= kTiny && std::fabs(a) >= kTiny)  // r is exact; the sign of RN(r) always is
    return select((r != 0.0) & ((r < 0.0) != (b < 0.0)), next_down_finite(q), q);
  if (r != 0.0) return (r < 0.0) != (b < 0.0) ? next_down(q) : q;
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
  return select(r < 0.0, next_down_finite(s), s);
}
inline double sqrt_up(double x) {
  if (x <= 0.0) return 0.0;
  const double s = std::sqrt(x);
  if (x == kInf) return kInf;
  const double r = std::fma(-s, s, x);
  if (x < kTiny && r == 0.0) return next_up(s);
  return select(r > 0.0, next_up_finite(s), s);
}

// ---- two lanes at once --------------------------------------------------------------------
// The hot paths of Interval round both bounds upward at once on (-lo, hi) pairs (rounding -x up
// is rounding x down), with GCC vector extensions: SSE2 at least, AVX with -mfma. The same
// error-free arguments as above, lane by lane; lanes whose operands or results leave the range
// where they apply (overflow, results below kTiny) report it and the caller takes the scalar path.
namespace lanes {
using v2d = double __attribute__((vector_size(16)));
using v2i = std::int64_t __attribute__((vector_size(16)));

using v2u = std::uint64_t __attribute__((vector_size(16)));

// Lanes that are not finite (discarded by the callers) must not overflow: unsigned arithmetic.
inline v2d next_up_finite(v2d x) {
  const v2d zero = {0.0, 0.0};
  const v2d y = x + zero;                    // -0 becomes +0
  const v2u neg = (v2u)((v2i)y < v2i{0, 0});  // all ones where negative
  return (v2d)((v2u)y + 1 + neg + neg);      // +1, or -1 where negative
}
inline v2d select(v2i m, v2d a, v2d b) { return (v2d)(((v2i)a & m) | ((v2i)b & ~m)); }
inline v2i finite(v2d x) {
  const v2i abs = (v2i)x & v2i{0x7fffffffffffffff, 0x7fffffffffffffff};
  return abs < v2i{0x7ff0000000000000, 0x7ff0000000000000};
}
inline bool all(v2i m) {
#ifdef __SSE2__
  return __builtin_ia32_movmskpd((v2d)m) == 3;
#else
  return (m[0] & m[1]) != 0;
#endif
}

// Upward a + b in both lanes; false if a sum is not finite (overflow, or an infinite operand:
// a finite sum has finite operands).
inline bool add_up(v2d a, v2d b, v2d& r) {
  const v2d s = a + b;
  const v2d bb = s - a;
  const v2d e = (a - (s - bb)) + (b - bb);
  const v2d zero = {0.0, 0.0}, minf = {-kInf, -kInf};
  const v2i keep = (e <= zero) & (e > minf);  // false for NaN: then step
  r = select(keep, s, next_up_finite(s));
  return all(finite(s));
}

// Upward a * b in both lanes; false unless kTiny <= |a b| <= max in both (the scalar path then
// handles zeros, infinities, overflow and underflow).
inline bool mul_up(v2d a, v2d b, v2d& r) {
  const v2d p = a * b;
  const v2d e = {std::fma(a[0], b[0], -p[0]), std::fma(a[1], b[1], -p[1])};
  const v2d zero = {0.0, 0.0};
  r = select(e > zero, next_up_finite(p), p);
  const v2i abs = (v2i)p & v2i{0x7fffffffffffffff, 0x7fffffffffffffff};
  const v2i ok = (abs < v2i{0x7ff0000000000000, 0x7ff0000000000000}) &
                 (abs >= v2i{0x0370000000000000, 0x0370000000000000});  // kTiny = 2^-968
  return all(ok);
}
}  // namespace lanes

}  // namespace catena::rounding
