// A plain MPFR real (round-to-nearest, fixed precision) for the tests' high-precision Newton:
// an independent computation of the true zero, evaluated from the same templated system.
#pragma once

#include <mpfr.h>

#include <array>
#include <utility>

namespace catena::test {

class MpReal {
 public:
  static constexpr mpfr_prec_t kPrec = 256;
  MpReal() { mpfr_init2(v_, kPrec); mpfr_set_zero(v_, 1); }
  MpReal(double x) { mpfr_init2(v_, kPrec); mpfr_set_d(v_, x, MPFR_RNDN); }  // NOLINT
  MpReal(int x) : MpReal(double(x)) {}                                       // NOLINT
  MpReal(const MpReal& o) { mpfr_init2(v_, kPrec); mpfr_set(v_, o.v_, MPFR_RNDN); }
  MpReal& operator=(const MpReal& o) { mpfr_set(v_, o.v_, MPFR_RNDN); return *this; }
  ~MpReal() { mpfr_clear(v_); }
  mpfr_ptr get() { return v_; }
  mpfr_srcptr get() const { return v_; }
  double to_double() const { return mpfr_get_d(v_, MPFR_RNDN); }
  MpReal& operator+=(const MpReal& y) { mpfr_add(v_, v_, y.v_, MPFR_RNDN); return *this; }
  MpReal& operator-=(const MpReal& y) { mpfr_sub(v_, v_, y.v_, MPFR_RNDN); return *this; }
  MpReal& operator*=(const MpReal& y) { mpfr_mul(v_, v_, y.v_, MPFR_RNDN); return *this; }
  MpReal& operator/=(const MpReal& y) { mpfr_div(v_, v_, y.v_, MPFR_RNDN); return *this; }

 private:
  mpfr_t v_;
};

inline MpReal operator+(MpReal x, const MpReal& y) { return x += y; }
inline MpReal operator-(MpReal x, const MpReal& y) { return x -= y; }
inline MpReal operator*(MpReal x, const MpReal& y) { return x *= y; }
inline MpReal operator/(MpReal x, const MpReal& y) { return x /= y; }
inline MpReal operator-(const MpReal& x) { MpReal r; mpfr_neg(r.get(), x.get(), MPFR_RNDN); return r; }
inline bool operator<(const MpReal& x, const MpReal& y) { return mpfr_less_p(x.get(), y.get()); }
inline bool operator<=(const MpReal& x, const MpReal& y) { return mpfr_lessequal_p(x.get(), y.get()); }
#define CATENA_MP_UNARY(name, fn) \
  inline MpReal name(const MpReal& x) { MpReal r; fn(r.get(), x.get(), MPFR_RNDN); return r; }
CATENA_MP_UNARY(sqrt, mpfr_sqrt)
CATENA_MP_UNARY(exp, mpfr_exp)
CATENA_MP_UNARY(log, mpfr_log)
CATENA_MP_UNARY(asinh, mpfr_asinh)
CATENA_MP_UNARY(sinh, mpfr_sinh)
CATENA_MP_UNARY(cosh, mpfr_cosh)
CATENA_MP_UNARY(abs, mpfr_abs)
#undef CATENA_MP_UNARY
inline MpReal sqr(const MpReal& x) { return x * x; }
inline double selector_value(const MpReal& x) { return x.to_double(); }

// |a - b| <= bound, decided in MPFR (b, bound doubles are exact there).
inline bool within(const MpReal& a, double b, double bound) {
  return abs(a - MpReal(b)) <= MpReal(bound);
}

}  // namespace catena::test
