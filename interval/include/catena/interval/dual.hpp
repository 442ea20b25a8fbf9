// Forward-mode dual numbers a + sum_k v_k eps_k, templated on their scalar.
//
// Dual<double, N> gives a value and its gradient in N directions; Dual<Interval, N> encloses
// both over a box; Dual<Dual<Interval, N>, N> encloses second derivatives. One templated model
// evaluated with these scalars is the only source of every Jacobian in catena.
//
// Functions are found by argument-dependent lookup, so templated code writes `sqrt(x)` after
// `using std::sqrt;` and gets the right overload for double, Interval, Dual or MpfrInterval.
#pragma once

#include <array>
#include <cmath>
#include <type_traits>

#include "catena/interval/interval.hpp"

namespace catena {

template <class T, int N>
struct Dual {
  T a{};                 // value
  std::array<T, N> v{};  // derivatives

  constexpr Dual() = default;
  constexpr Dual(const T& value) : a(value) {}  // NOLINT: a constant has no derivative
  template <class S>
    requires std::is_arithmetic_v<S> && (!std::is_same_v<S, T>)
  constexpr Dual(S value) : a(T(value)) {}  // NOLINT
  // The k-th independent variable.
  static Dual variable(const T& value, int k) {
    Dual d(value);
    d.v[k] = T(1.0);
    return d;
  }

  Dual& operator+=(const Dual& y) { return *this = *this + y; }
  Dual& operator-=(const Dual& y) { return *this = *this - y; }
  Dual& operator*=(const Dual& y) { return *this = *this * y; }
  Dual& operator/=(const Dual& y) { return *this = *this / y; }
};

template <class T>
struct is_dual : std::false_type {};
template <class T, int N>
struct is_dual<Dual<T, N>> : std::true_type {};

// The result of a unary function: f(a) and its derivative f'(a).
template <class T, int N>
Dual<T, N> chain(const Dual<T, N>& x, const T& f, const T& df) {
  Dual<T, N> r(f);
  for (int k = 0; k < N; ++k) r.v[k] = df * x.v[k];
  return r;
}

template <class T, int N>
Dual<T, N> operator+(const Dual<T, N>& x) { return x; }
template <class T, int N>
Dual<T, N> operator-(const Dual<T, N>& x) {
  Dual<T, N> r(-x.a);
  for (int k = 0; k < N; ++k) r.v[k] = -x.v[k];
  return r;
}
template <class T, int N>
Dual<T, N> operator+(const Dual<T, N>& x, const Dual<T, N>& y) {
  Dual<T, N> r(x.a + y.a);
  for (int k = 0; k < N; ++k) r.v[k] = x.v[k] + y.v[k];
  return r;
}
template <class T, int N>
Dual<T, N> operator-(const Dual<T, N>& x, const Dual<T, N>& y) {
  Dual<T, N> r(x.a - y.a);
  for (int k = 0; k < N; ++k) r.v[k] = x.v[k] - y.v[k];
  return r;
}
template <class T, int N>
Dual<T, N> operator*(const Dual<T, N>& x, const Dual<T, N>& y) {
  Dual<T, N> r(x.a * y.a);
  for (int k = 0; k < N; ++k) r.v[k] = x.a * y.v[k] + y.a * x.v[k];
  return r;
}
template <class T, int N>
Dual<T, N> operator/(const Dual<T, N>& x, const Dual<T, N>& y) {
  const T q = x.a / y.a;
  Dual<T, N> r(q);
  for (int k = 0; k < N; ++k) r.v[k] = (x.v[k] - q * y.v[k]) / y.a;
  return r;
}

// Mixed operations with a plain constant (double or the dual's own scalar).
#define CATENA_DUAL_MIXED(OP)                                                       \
  template <class T, int N, class S>                                                \
    requires(!is_dual<S>::value)                                                    \
  Dual<T, N> operator OP(const Dual<T, N>& x, const S& c) {                         \
    return x OP Dual<T, N>(T(c));                                                   \
  }                                                                                 \
  template <class T, int N, class S>                                                \
    requires(!is_dual<S>::value)                                                    \
  Dual<T, N> operator OP(const S& c, const Dual<T, N>& x) {                         \
    return Dual<T, N>(T(c)) OP x;                                                   \
  }
CATENA_DUAL_MIXED(+)
CATENA_DUAL_MIXED(-)
CATENA_DUAL_MIXED(*)
CATENA_DUAL_MIXED(/)
#undef CATENA_DUAL_MIXED

// Elementary functions by the chain rule; T's own functions are found by ADL or std.
template <class T, int N>
Dual<T, N> sqr(const Dual<T, N>& x) {
  return chain(x, sqr(x.a), T(2.0) * x.a);
}
template <class T, int N>
Dual<T, N> sqrt(const Dual<T, N>& x) {
  using std::sqrt;
  const T s = sqrt(x.a);
  return chain(x, s, T(0.5) / s);
}
template <class T, int N>
Dual<T, N> pow(const Dual<T, N>& x, int n) {
  using std::pow;
  if (n == 0) return Dual<T, N>(T(1.0));
  return chain(x, pow(x.a, n), T(double(n)) * pow(x.a, n - 1));
}
template <class T, int N>
Dual<T, N> exp(const Dual<T, N>& x) {
  using std::exp;
  const T e = exp(x.a);
  return chain(x, e, e);
}
template <class T, int N>
Dual<T, N> expm1(const Dual<T, N>& x) {
  using std::exp;
  using std::expm1;
  return chain(x, expm1(x.a), exp(x.a));
}
template <class T, int N>
Dual<T, N> log(const Dual<T, N>& x) {
  using std::log;
  return chain(x, log(x.a), T(1.0) / x.a);
}
template <class T, int N>
Dual<T, N> log1p(const Dual<T, N>& x) {
  using std::log1p;
  return chain(x, log1p(x.a), T(1.0) / (T(1.0) + x.a));
}
template <class T, int N>
Dual<T, N> sinh(const Dual<T, N>& x) {
  using std::cosh;
  using std::sinh;
  return chain(x, sinh(x.a), cosh(x.a));
}
template <class T, int N>
Dual<T, N> cosh(const Dual<T, N>& x) {
  using std::cosh;
  using std::sinh;
  return chain(x, cosh(x.a), sinh(x.a));
}
template <class T, int N>
Dual<T, N> tanh(const Dual<T, N>& x) {
  using std::tanh;
  const T t = tanh(x.a);
  return chain(x, t, T(1.0) - t * t);
}
template <class T, int N>
Dual<T, N> asinh(const Dual<T, N>& x) {
  using std::asinh;
  using std::sqrt;
  return chain(x, asinh(x.a), T(1.0) / sqrt(T(1.0) + sqr(x.a)));
}
template <class T, int N>
Dual<T, N> atan(const Dual<T, N>& x) {
  using std::atan;
  return chain(x, atan(x.a), T(1.0) / (T(1.0) + sqr(x.a)));
}
template <class T, int N>
Dual<T, N> sin(const Dual<T, N>& x) {
  using std::cos;
  using std::sin;
  return chain(x, sin(x.a), cos(x.a));
}
template <class T, int N>
Dual<T, N> cos(const Dual<T, N>& x) {
  using std::cos;
  using std::sin;
  return chain(x, cos(x.a), -sin(x.a));
}
template <class T, int N>
Dual<T, N> atan2(const Dual<T, N>& y, const Dual<T, N>& x) {
  using std::atan2;
  const T r2 = sqr(x.a) + sqr(y.a);
  Dual<T, N> r(atan2(y.a, x.a));
  for (int k = 0; k < N; ++k) r.v[k] = (x.a * y.v[k] - y.a * x.v[k]) / r2;
  return r;
}

// |x|, min and max: Lipschitz, not smooth. Where x may be 0 the derivative of |x| is enclosed by
// [-1, 1] (Clarke's generalized gradient) for interval scalars, and is 0 for double; a second
// derivative there does not exist and is unbounded (entire; NaN for double).
inline bool may_be_zero(double x) { return x == 0.0; }
inline bool may_be_zero(const Interval& x) { return contains(x, 0.0); }
template <class T, int N>
bool may_be_zero(const Dual<T, N>& x) { return may_be_zero(x.a); }

inline double unbounded_like(double) { return std::numeric_limits<double>::quiet_NaN(); }
inline Interval unbounded_like(const Interval&) { return Interval::entire(); }
template <class T, int N>
Dual<T, N> unbounded_like(const Dual<T, N>& x) {
  Dual<T, N> r(unbounded_like(x.a));
  for (int k = 0; k < N; ++k) r.v[k] = unbounded_like(x.a);
  return r;
}

inline double abs_slope(double x) { return x > 0.0 ? 1.0 : x < 0.0 ? -1.0 : 0.0; }
inline Interval abs_slope(const Interval& x) {
  if (x.is_empty()) return x;
  return certainly_positive(x) ? Interval(1.0) : certainly_negative(x) ? Interval(-1.0) : Interval(-1.0, 1.0);
}
template <class T, int N>
Dual<T, N> abs_slope(const Dual<T, N>& x) {
  Dual<T, N> r(abs_slope(x.a));
  if (may_be_zero(x.a))
    for (int k = 0; k < N; ++k) r.v[k] = unbounded_like(x.a);
  return r;
}

template <class T, int N>
Dual<T, N> abs(const Dual<T, N>& x) {
  using std::abs;
  return chain(x, abs(x.a), abs_slope(x.a));
}
// min = (x + y - |x - y|) / 2 and max = (x + y + |x - y|) / 2: identities on the whole domain,
// so their derivatives enclose the generalized gradient; the value is taken directly (tighter).
template <class T, int N>
Dual<T, N> min(const Dual<T, N>& x, const Dual<T, N>& y) {
  using std::min;
  Dual<T, N> r = (x + y - abs(x - y)) * 0.5;
  r.a = min(x.a, y.a);
  return r;
}
template <class T, int N>
Dual<T, N> max(const Dual<T, N>& x, const Dual<T, N>& y) {
  using std::max;
  Dual<T, N> r = (x + y + abs(x - y)) * 0.5;
  r.a = max(x.a, y.a);
  return r;
}
template <class T, int N>
Dual<T, N> tan(const Dual<T, N>& x) {
  using std::tan;
  const T t = tan(x.a);
  return chain(x, t, T(1.0) + sqr(t));
}

// The plain value, through any depth of nesting.
inline double value_of(double x) { return x; }
template <class T, int N>
auto value_of(const Dual<T, N>& x) { return value_of(x.a); }
template <class T, int N>
double selector_value(const Dual<T, N>& x) { return selector_value(x.a); }

}  // namespace catena
