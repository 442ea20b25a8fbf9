// Intervals with MPFR endpoints at a chosen precision, for the verify module and for reference
// values in the tests. It plugs into the same templated code as Interval: the same free
// functions (+ - * /, sqr, sqrt, pow, exp, expm1, log, log1p, sinh, cosh, tanh, asinh, atan,
// atan2, sin, cos, abs, min, max, mid, rad, width, mag, mig, contains, subset, interior,
// intersect, hull, selector_value), construction from double and int, and Dual<MpfrInterval, N>.
//
// Precision: per object. A new object takes the calling thread's default precision
// (MpfrInterval::default_precision(), 256 bits until set_default_precision or a PrecisionScope
// changes it; thread-local, so OpenMP workers do not share it). The result of an operation has
// the larger precision of its operands. A double fits exactly at 53 bits or more; below that
// construction rounds outward.
//
// Rounding: MPFR rounds each operation correctly in the direction asked, so lower endpoints are
// computed with MPFR_RNDD and upper ones with MPFR_RNDU: no ulp margins are needed. sin and cos
// locate their extrema with an enclosure of pi at the working precision (mpfr_const_pi rounded
// down and up); arguments beyond 2^60 give [-1, 1]. Empty and unbounded intervals follow
// Interval's conventions (interval/README.md): empty is any lo > hi, unbounded ends are +-inf.
#pragma once

#include <mpfr.h>

#include <iosfwd>
#include <string>
#include <type_traits>

#include "catena/interval/interval.hpp"

namespace catena {

class MpfrInterval {
 private:
  struct FromLong {};

 public:
  static mpfr_prec_t default_precision();
  static void set_default_precision(mpfr_prec_t bits);
  // Sets the thread's default precision for its lifetime, then restores the previous one.
  class PrecisionScope {
   public:
    explicit PrecisionScope(mpfr_prec_t bits) : saved_(default_precision()) {
      set_default_precision(bits);
    }
    ~PrecisionScope() { set_default_precision(saved_); }
    PrecisionScope(const PrecisionScope&) = delete;
    PrecisionScope& operator=(const PrecisionScope&) = delete;

   private:
    mpfr_prec_t saved_;
  };

  MpfrInterval();                                  // [0, 0]
  MpfrInterval(double x);                          // NOLINT: implicit, as a scalar must be
  MpfrInterval(double lo, double hi);
  template <class I>
    requires std::is_integral_v<I>
  MpfrInterval(I x) : MpfrInterval(FromLong{}, static_cast<long>(x)) {}  // NOLINT
  explicit MpfrInterval(const Interval& x);
  // The decimal number s (e.g. "0.1"), enclosed.
  explicit MpfrInterval(const std::string& s);
  MpfrInterval(const MpfrInterval& o);
  MpfrInterval(MpfrInterval&& o) noexcept;
  MpfrInterval& operator=(const MpfrInterval& o);
  MpfrInterval& operator=(MpfrInterval&& o) noexcept;
  ~MpfrInterval();

  // An uninitialised-value interval of the given precision (endpoints NaN until set).
  static MpfrInterval with_precision(mpfr_prec_t bits);
  static MpfrInterval empty();
  static MpfrInterval entire();

  mpfr_prec_t precision() const { return mpfr_get_prec(lo_); }
  mpfr_srcptr lo() const { return lo_; }
  mpfr_srcptr hi() const { return hi_; }
  mpfr_ptr lo() { return lo_; }
  mpfr_ptr hi() { return hi_; }
  bool is_empty() const { return !mpfr_lessequal_p(lo_, hi_); }
  bool is_bounded() const { return mpfr_number_p(lo_) && mpfr_number_p(hi_); }
  // Double bounds, rounded outward.
  double lo_down() const { return mpfr_get_d(lo_, MPFR_RNDD); }
  double hi_up() const { return mpfr_get_d(hi_, MPFR_RNDU); }

  MpfrInterval& operator+=(const MpfrInterval& y);
  MpfrInterval& operator-=(const MpfrInterval& y);
  MpfrInterval& operator*=(const MpfrInterval& y);
  MpfrInterval& operator/=(const MpfrInterval& y);

 private:
  MpfrInterval(FromLong, long x);
  mpfr_t lo_, hi_;
};

// The smallest Interval that contains x.
Interval to_interval(const MpfrInterval& x);

MpfrInterval operator+(const MpfrInterval& x);
MpfrInterval operator-(const MpfrInterval& x);
MpfrInterval operator+(const MpfrInterval& x, const MpfrInterval& y);
MpfrInterval operator-(const MpfrInterval& x, const MpfrInterval& y);
MpfrInterval operator*(const MpfrInterval& x, const MpfrInterval& y);
MpfrInterval operator/(const MpfrInterval& x, const MpfrInterval& y);
bool operator==(const MpfrInterval& a, const MpfrInterval& b);

MpfrInterval sqr(const MpfrInterval& x);
MpfrInterval sqrt(const MpfrInterval& x);
MpfrInterval pow(const MpfrInterval& x, int n);
MpfrInterval abs(const MpfrInterval& x);
MpfrInterval min(const MpfrInterval& x, const MpfrInterval& y);
MpfrInterval max(const MpfrInterval& x, const MpfrInterval& y);
MpfrInterval exp(const MpfrInterval& x);
MpfrInterval expm1(const MpfrInterval& x);
MpfrInterval log(const MpfrInterval& x);
MpfrInterval log1p(const MpfrInterval& x);
MpfrInterval sinh(const MpfrInterval& x);
MpfrInterval cosh(const MpfrInterval& x);
MpfrInterval tanh(const MpfrInterval& x);
MpfrInterval asinh(const MpfrInterval& x);
MpfrInterval atan(const MpfrInterval& x);
MpfrInterval atan2(const MpfrInterval& y, const MpfrInterval& x);
MpfrInterval sin(const MpfrInterval& x);
MpfrInterval cos(const MpfrInterval& x);
MpfrInterval pi_enclosure(mpfr_prec_t bits);

// mid: a point interval inside X (the rounded midpoint), at X's precision; rad, width, mag: upper
// bounds as doubles, mig: a lower bound.
MpfrInterval mid(const MpfrInterval& x);
double rad(const MpfrInterval& x);
double width(const MpfrInterval& x);
double mag(const MpfrInterval& x);
double mig(const MpfrInterval& x);
bool contains(const MpfrInterval& x, double v);
bool contains(const MpfrInterval& x, mpfr_srcptr v);
bool subset(const MpfrInterval& a, const MpfrInterval& b);
bool interior(const MpfrInterval& a, const MpfrInterval& b);
MpfrInterval intersect(const MpfrInterval& a, const MpfrInterval& b);
MpfrInterval hull(const MpfrInterval& a, const MpfrInterval& b);
double selector_value(const MpfrInterval& x);

std::ostream& operator<<(std::ostream& os, const MpfrInterval& x);

// For Dual<MpfrInterval, N> (see dual.hpp).
inline bool may_be_zero(const MpfrInterval& x) { return contains(x, 0.0); }
inline MpfrInterval unbounded_like(const MpfrInterval&) { return MpfrInterval::entire(); }
MpfrInterval abs_slope(const MpfrInterval& x);

inline MpfrInterval& MpfrInterval::operator+=(const MpfrInterval& y) { return *this = *this + y; }
inline MpfrInterval& MpfrInterval::operator-=(const MpfrInterval& y) { return *this = *this - y; }
inline MpfrInterval& MpfrInterval::operator*=(const MpfrInterval& y) { return *this = *this * y; }
inline MpfrInterval& MpfrInterval::operator/=(const MpfrInterval& y) { return *this = *this / y; }

}  // namespace catena
