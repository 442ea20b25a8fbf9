// Reverse (backward) operations for HC4-style contraction.
//
// For a constraint z = f(x) or z = f(x, y) with x in X, y in Y, z in Z, bwd_f(Z, X[, Y])
// replaces X (and Y) by an enclosure of the points that can satisfy it:
//   X <- X ∩ { x : exists y in Y with f(x, y) in Z },  Y likewise.
// They never remove a point (x, y) with f(x, y) in Z (the inclusion property of the forward
// functions they are built from), but need not return the tightest such box. Each returns false
// when a contracted interval became empty (the constraint has no solution in the box), true
// otherwise; the arguments are then in that state (some may be empty). Z is not contracted: the
// forward pass of HC4 intersects Z with f(X, Y) itself.
//
//   bwd_add(Z, X, Y)   z = x + y          bwd_sub(Z, X, Y)   z = x - y
//   bwd_mul(Z, X, Y)   z = x * y          bwd_div(Z, X, Y)   z = x / y
//   bwd_neg(Z, X)      z = -x             bwd_abs(Z, X)      z = |x|
//   bwd_sqr(Z, X)      z = x^2            bwd_pow(Z, X, n)   z = x^n (n an int)
//   bwd_sqrt(Z, X)     z = sqrt(x)
//   bwd_exp, bwd_expm1, bwd_log, bwd_log1p, bwd_sinh, bwd_cosh, bwd_tanh, bwd_asinh, bwd_atan
//   bwd_sin(Z, X), bwd_cos(Z, X)     (periodic: contracts within at most 8 periods, else no-op)
//   bwd_atan2(Z, Y, X) z = atan2(y, x)    (contracts only through the quadrant constraints)
//   bwd_min(Z, X, Y), bwd_max(Z, X, Y)
//
// Typical use, for z = x * y + sin(x):  t1 = X * Y; t2 = sin(X); Z' = Z ∩ (t1 + t2);
//   bwd_add(Z', t1, t2); bwd_sin(t2, X); bwd_mul(t1, X, Y);
#pragma once

#include "catena/interval/interval.hpp"

namespace catena {

bool bwd_add(const Interval& z, Interval& x, Interval& y);
bool bwd_sub(const Interval& z, Interval& x, Interval& y);
bool bwd_mul(const Interval& z, Interval& x, Interval& y);
bool bwd_div(const Interval& z, Interval& x, Interval& y);
bool bwd_neg(const Interval& z, Interval& x);
bool bwd_abs(const Interval& z, Interval& x);
bool bwd_sqr(const Interval& z, Interval& x);
bool bwd_pow(const Interval& z, Interval& x, int n);
bool bwd_sqrt(const Interval& z, Interval& x);
bool bwd_exp(const Interval& z, Interval& x);
bool bwd_expm1(const Interval& z, Interval& x);
bool bwd_log(const Interval& z, Interval& x);
bool bwd_log1p(const Interval& z, Interval& x);
bool bwd_sinh(const Interval& z, Interval& x);
bool bwd_cosh(const Interval& z, Interval& x);
bool bwd_tanh(const Interval& z, Interval& x);
bool bwd_asinh(const Interval& z, Interval& x);
bool bwd_atan(const Interval& z, Interval& x);
bool bwd_sin(const Interval& z, Interval& x);
bool bwd_cos(const Interval& z, Interval& x);
bool bwd_atan2(const Interval& z, Interval& y, Interval& x);
bool bwd_min(const Interval& z, Interval& x, Interval& y);
bool bwd_max(const Interval& z, Interval& x, Interval& y);

// The n-th root of the non-negative part of X, n >= 1 (rigorous: checked by directed powers).
Interval nth_root(const Interval& x, int n);

}  // namespace catena
