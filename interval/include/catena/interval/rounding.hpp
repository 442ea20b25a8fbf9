// Directed rounding of the four operations and sqrt, without touching the FPU rounding mode.
//
// Why error-free transformations rather than fesetround: the mode is per-thread state that
// OpenMP workers, Eigen, Ipopt and libm would all have to agree on, and GCC folds and reorders
// around it unless every caller is compiled with -frounding-math. Here every operation is
// computed once in round-to-nearest and its exact rounding error is recovered (TwoSum for + and -,
// fma for *, / and sqrt). The sign of that error says on which side of the exact result the
// rounded one lies, so the result is corrected by one ulp only when it must be: the bounds are the
// correctly rounded-down / rounded-up results, as with a mode switch, with no shared state.
// Where an error term could underflow (results below 2^-968 in magnitude) the exact error is not
// representable, and we step one ulp outward unconditionally: still a valid bound.
//
// Requires IEEE binary64, no -ffast-math, no fp contraction (cmake/CatenaOptions.cmake).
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

inline double add_down(double a, double b) {
  const double s = a + b;
  if (!std::isfinite(s)) return std::isfinite(a) && std::isfinite(b) ? clamp_down(s) : s;
  return two_sum_err(a, b, s) < 0.0 ? next_down(s) : s;
}
inline double add_up(double a, double b) {
  const double s = a + b;
  if (!std::isfinite(s)) return std::isfinite(a) && std::isfinite(b) ? clamp_up(s) : s;
  return two_sum_err(a, b, s) > 0.0 ? next_up(s) : s;
}
inline double sub_down(double a, double b) { return add_down(a, -b); }
inline double sub_up(double a, double b) { return add_up(a, -b); }

// Products with the convention 0 * inf = 0 (interval endpoints stand for sets of reals).
inline double mul_down(double a, double b) {
  if (a == 0.0 || b == 0.0) return 0.0;
  const double p = a * b;
  if (!std::isfinite(p)) return std::isfinite(a) && std::isfinite(b) ? clamp_down(p) : p;
  if (std::fabs(p) < kTiny) return next_down(p);
  return std::fma(a, b, -p) < 0.0 ? next_down(p) : p;
}
inline double mul_up(double a, double b) {
  if (a == 0.0 || b == 0.0) return 0.0;
  const double p = a * b;
  if (!std::isfinite(p)) return std::isfinite(a) && std::isfinite(b) ? clamp_up(p) : p;
  if (std::fabs(p) < kTiny) return next_up(p);
  return std::fma(a, b, -p) > 0.0 ? next_up(p) : p;
}

// Quotients of a by b != 0. a - q b = r exactly (fma), and a / b - q = r / b.
inline double div_down(double a, double b) {
  if (a == 0.0) return 0.0;
  const double q = a / b;
  if (!std::isfinite(q)) return std::isfinite(a) ? clamp_down(q) : q;
  if (std::isinf(b)) return q == 0.0 ? ((a > 0) == (b > 0) ? 0.0 : next_down(0.0)) : q;
  if (std::fabs(q) < kTiny || std::fabs(a) < kTiny) return next_down(q);
  const double r = std::fma(-q, b, a);
  return (r != 0.0 && ((r < 0.0) != (b < 0.0))) ? next_down(q) : q;
}
inline double div_up(double a, double b) { return -div_down(-a, b); }

inline double sqrt_down(double x) {
  if (x <= 0.0) return 0.0;
  const double s = std::sqrt(x);
  if (x == kInf) return kMax;
  if (x < kTiny) return next_down(s);
  return std::fma(-s, s, x) < 0.0 ? next_down(s) : s;
}
inline double sqrt_up(double x) {
  if (x <= 0.0) return 0.0;
  const double s = std::sqrt(x);
  if (x == kInf) return kInf;
  if (x < kTiny) return next_up(s);
  return std::fma(-s, s, x) > 0.0 ? next_up(s) : s;
}

}  // namespace catena::rounding
