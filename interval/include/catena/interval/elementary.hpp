// Elementary functions of intervals. Each returns an enclosure of the image of X (restricted to
// the function's domain: sqrt([-1, 4]) = [0, 2], log([-1, 0]) = empty).
//
// Monotone functions are evaluated endpoint by endpoint. libm is not correctly rounded: every
// libm result is widened outward by the ulp margin documented for that function in
// interval/README.md, and clamped to the function's known range.
#pragma once

namespace catena {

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
Interval atan(const Interval& x);
Interval atan2(const Interval& y, const Interval& x);
Interval sin(const Interval& x);
Interval cos(const Interval& x);

}  // namespace catena
