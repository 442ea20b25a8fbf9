// Elementary functions of intervals. Each returns an enclosure of the image of X (restricted to
// the function's domain: sqrt([-1, 4]) = [0, 2], log([-1, 0]) = empty).
//
// Monotone functions are evaluated endpoint by endpoint. libm is not correctly rounded: every
// libm result is widened outward by the ulp margin of that function (libm_ulps below, justified
// in interval/README.md), and clamped to the function's known range. Non-monotone functions
// (sqr, even pow, cosh, sin, cos, atan2) locate their extrema rigorously first.
#pragma once

namespace catena {

// Outward widening, in ulps, applied to each libm result: glibc's documented maximal error for
// x86_64 plus a safety margin of 2 (interval/README.md). A point argument therefore gives an
// enclosure at most 2 * k + 1 ulps wide.
namespace libm_ulps {
inline constexpr int exp = 3, expm1 = 3, log = 3, log1p = 3;
inline constexpr int sinh = 4, cosh = 4, tanh = 4, asinh = 4, acosh = 4, atanh = 4;
inline constexpr int atan = 3, atan2 = 3, sin = 3, cos = 3, tan = 4, asin = 3, acos = 3;
}  // namespace libm_ulps

// Rigorous enclosures of pi and pi/2 (adjacent doubles).
inline constexpr double kPiLo = 0x1.921fb54442d18p+1, kPiHi = 0x1.921fb54442d19p+1;
inline constexpr double kHalfPiLo = 0x1.921fb54442d18p+0, kHalfPiHi = 0x1.921fb54442d19p+0;
Interval pi_enclosure();

Interval sqr(const Interval& x);
Interval sqrt(const Interval& x);
Interval pow(const Interval& x, int n);
Interval abs(const Interval& x);
Interval min(const Interval& x, const Interval& y);
Interval max(const Interval& x, const Interval& y);

Interval exp(const Interval& x);
Interval expm1(const Interval& x);
Interval log(const Interval& x);
Interval log1p(const Interval& x);
Interval sinh(const Interval& x);
Interval cosh(const Interval& x);
Interval tanh(const Interval& x);
Interval asinh(const Interval& x);
Interval acosh(const Interval& x);   // domain [1, inf)
Interval atanh(const Interval& x);   // domain (-1, 1); +-1 give +-inf endpoints
Interval atan(const Interval& x);
// The angle of the points (x, y) of the box X x Y, origin excluded, in [-pi, pi]; a box that
// meets the negative x-axis with y of both signs gives [-pi, pi].
Interval atan2(const Interval& y, const Interval& x);
// sin and cos: extrema located with the pi enclosure; |x| > 2^50 gives [-1, 1].
Interval sin(const Interval& x);
Interval cos(const Interval& x);
// tan on the principal branch only: X must lie in (-pi/2, pi/2), else entire.
Interval tan(const Interval& x);
Interval asin(const Interval& x);    // domain [-1, 1]
Interval acos(const Interval& x);    // domain [-1, 1]

}  // namespace catena
