#include "catena/interval/mpfr_interval.hpp"

#include <algorithm>
#include <ostream>
#include <stdexcept>

namespace catena {

namespace {
thread_local mpfr_prec_t g_default_precision = 256;

mpfr_prec_t prec2(const MpfrInterval& x, const MpfrInterval& y) {
  return std::max(x.precision(), y.precision());
}

// Endpoint product with 0 * inf = 0 (endpoints stand for sets of reals).
void mul_end(mpfr_ptr r, mpfr_srcptr a, mpfr_srcptr b, mpfr_rnd_t rnd) {
  if (mpfr_zero_p(a) || mpfr_zero_p(b)) {
    mpfr_set_zero(r, 1);
  } else {
    mpfr_mul(r, a, b, rnd);
  }
}

// An increasing MPFR function, endpoint by endpoint, on X ∩ [dlo, dhi].
template <class F>
MpfrInterval increasing(const MpfrInterval& x, F f, double dlo = -rounding::kInf,
                        double dhi = rounding::kInf) {
  MpfrInterval d = intersect(x, MpfrInterval(dlo, dhi));
  if (d.is_empty()) return MpfrInterval::empty();
  MpfrInterval r = MpfrInterval::with_precision(x.precision());
  f(r.lo(), d.lo(), MPFR_RNDD);
  f(r.hi(), d.hi(), MPFR_RNDU);
  return r;
}

// |x| bounds: mig (down) and mag (up), exact.
void mig_mag(const MpfrInterval& x, mpfr_ptr m, mpfr_ptr M) {
  if (mpfr_sgn(x.lo()) >= 0) {
    mpfr_set(m, x.lo(), MPFR_RNDD);
    mpfr_set(M, x.hi(), MPFR_RNDU);
  } else if (mpfr_sgn(x.hi()) <= 0) {
    mpfr_neg(m, x.hi(), MPFR_RNDD);
    mpfr_neg(M, x.lo(), MPFR_RNDU);
  } else {
    mpfr_set_zero(m, 1);
    if (mpfr_cmpabs(x.lo(), x.hi()) > 0) {
      mpfr_neg(M, x.lo(), MPFR_RNDU);
    } else {
      mpfr_set(M, x.hi(), MPFR_RNDU);
    }
  }
}

// Can X / (pi/2), enclosed by [qlo, qhi] (|q| < 2^62), hold an integer j with j = m mod 4?
bool may_hit(mpfr_srcptr qlo, mpfr_srcptr qhi, long m) {
  mpfr_t j;
  mpfr_init2(j, 64);
  mpfr_ceil(j, qlo);
  const long jl = mpfr_get_si(j, MPFR_RNDN);
  mpfr_clear(j);
  long r = (jl - m) % 4;
  if (r < 0) r += 4;
  const long first = r == 0 ? jl : jl + (4 - r);
  return mpfr_cmp_si(qhi, first) >= 0;
}

template <class F>
MpfrInterval periodic(const MpfrInterval& x, F f, long max_class, long min_class) {
  if (x.is_empty()) return x;
  const mpfr_prec_t p = x.precision();
  MpfrInterval whole = MpfrInterval::with_precision(p);
  mpfr_set_si(whole.lo(), -1, MPFR_RNDN);
  mpfr_set_si(whole.hi(), 1, MPFR_RNDN);
  auto huge = [](mpfr_srcptr v) { return !mpfr_zero_p(v) && mpfr_get_exp(v) > 60; };
  if (!x.is_bounded() || huge(x.lo()) || huge(x.hi())) return whole;
  MpfrInterval half_pi = pi_enclosure(p + 10);
  mpfr_div_2ui(half_pi.lo(), half_pi.lo(), 1, MPFR_RNDD);
  mpfr_div_2ui(half_pi.hi(), half_pi.hi(), 1, MPFR_RNDU);
  const MpfrInterval q = x / half_pi;
  MpfrInterval w = MpfrInterval::with_precision(p);
  mpfr_sub(w.lo(), q.hi(), q.lo(), MPFR_RNDU);
  if (mpfr_cmp_ui(w.lo(), 4) >= 0) return whole;
  MpfrInterval r = MpfrInterval::with_precision(p);
  MpfrInterval t = MpfrInterval::with_precision(p);
  if (may_hit(q.lo(), q.hi(), max_class)) {
    mpfr_set_ui(r.hi(), 1, MPFR_RNDN);
  } else {
    f(t.lo(), x.lo(), MPFR_RNDU);
    f(t.hi(), x.hi(), MPFR_RNDU);
    mpfr_max(r.hi(), t.lo(), t.hi(), MPFR_RNDU);
  }
  if (may_hit(q.lo(), q.hi(), min_class)) {
    mpfr_set_si(r.lo(), -1, MPFR_RNDN);
  } else {
    f(t.lo(), x.lo(), MPFR_RNDD);
    f(t.hi(), x.hi(), MPFR_RNDD);
    mpfr_min(r.lo(), t.lo(), t.hi(), MPFR_RNDD);
  }
  return intersect(r, whole);
}
}  // namespace

mpfr_prec_t MpfrInterval::default_precision() { return g_default_precision; }
void MpfrInterval::set_default_precision(mpfr_prec_t bits) {
  if (bits < MPFR_PREC_MIN || bits > MPFR_PREC_MAX)
    throw std::invalid_argument("MpfrInterval: precision out of MPFR's range");
  g_default_precision = bits;
}

MpfrInterval::MpfrInterval() : MpfrInterval(0.0) {}
MpfrInterval::MpfrInterval(double x) : MpfrInterval(Interval(x).lo(), Interval(x).hi()) {}
MpfrInterval::MpfrInterval(double lo, double hi) {
  mpfr_init2(lo_, g_default_precision);
  mpfr_init2(hi_, g_default_precision);
  mpfr_set_d(lo_, lo, MPFR_RNDD);
  mpfr_set_d(hi_, hi, MPFR_RNDU);
}
MpfrInterval::MpfrInterval(FromLong, long x) {
  mpfr_init2(lo_, g_default_precision);
  mpfr_init2(hi_, g_default_precision);
  mpfr_set_si(lo_, x, MPFR_RNDD);
  mpfr_set_si(hi_, x, MPFR_RNDU);
}
MpfrInterval::MpfrInterval(const Interval& x) : MpfrInterval(x.lo(), x.hi()) {}
MpfrInterval::MpfrInterval(const std::string& s) {
  mpfr_init2(lo_, g_default_precision);
  mpfr_init2(hi_, g_default_precision);
  if (mpfr_set_str(lo_, s.c_str(), 10, MPFR_RNDD) != 0 ||
      mpfr_set_str(hi_, s.c_str(), 10, MPFR_RNDU) != 0) {
    mpfr_clear(lo_);
    mpfr_clear(hi_);
    throw std::invalid_argument("MpfrInterval: not a decimal number: '" + s + "'");
  }
}
MpfrInterval::MpfrInterval(const MpfrInterval& o) {
  mpfr_init2(lo_, o.precision());
  mpfr_init2(hi_, o.precision());
  mpfr_set(lo_, o.lo_, MPFR_RNDD);
  mpfr_set(hi_, o.hi_, MPFR_RNDU);
}
MpfrInterval::MpfrInterval(MpfrInterval&& o) noexcept : MpfrInterval(FromLong{}, 0) {
  mpfr_swap(lo_, o.lo_);
  mpfr_swap(hi_, o.hi_);
}
MpfrInterval& MpfrInterval::operator=(const MpfrInterval& o) {
  if (this == &o) return *this;
  mpfr_set_prec(lo_, o.precision());
  mpfr_set_prec(hi_, o.precision());
  mpfr_set(lo_, o.lo_, MPFR_RNDD);
  mpfr_set(hi_, o.hi_, MPFR_RNDU);
  return *this;
}
MpfrInterval& MpfrInterval::operator=(MpfrInterval&& o) noexcept {
  mpfr_swap(lo_, o.lo_);
  mpfr_swap(hi_, o.hi_);
  return *this;
}
MpfrInterval::~MpfrInterval() {
  mpfr_clear(lo_);
  mpfr_clear(hi_);
}

MpfrInterval MpfrInterval::with_precision(mpfr_prec_t bits) {
  PrecisionScope scope(bits);
  MpfrInterval r;
  mpfr_set_nan(r.lo_);
  mpfr_set_nan(r.hi_);
  return r;
}
MpfrInterval MpfrInterval::empty() { return MpfrInterval(rounding::kInf, -rounding::kInf); }
MpfrInterval MpfrInterval::entire() { return MpfrInterval(-rounding::kInf, rounding::kInf); }

Interval to_interval(const MpfrInterval& x) {
  if (x.is_empty()) return Interval::empty();
  return {x.lo_down(), x.hi_up()};
}

MpfrInterval operator+(const MpfrInterval& x) { return x; }
MpfrInterval operator-(const MpfrInterval& x) {
  if (x.is_empty()) return x;
  MpfrInterval r = MpfrInterval::with_precision(x.precision());
  mpfr_neg(r.lo(), x.hi(), MPFR_RNDD);
  mpfr_neg(r.hi(), x.lo(), MPFR_RNDU);
  return r;
}

MpfrInterval operator+(const MpfrInterval& x, const MpfrInterval& y) {
  if (x.is_empty() || y.is_empty()) return MpfrInterval::empty();
  MpfrInterval r = MpfrInterval::with_precision(prec2(x, y));
  mpfr_add(r.lo(), x.lo(), y.lo(), MPFR_RNDD);
  mpfr_add(r.hi(), x.hi(), y.hi(), MPFR_RNDU);
  return r;
}
MpfrInterval operator-(const MpfrInterval& x, const MpfrInterval& y) { return x + (-y); }

MpfrInterval operator*(const MpfrInterval& x, const MpfrInterval& y) {
  if (x.is_empty() || y.is_empty()) return MpfrInterval::empty();
  const mpfr_prec_t p = prec2(x, y);
  MpfrInterval r = MpfrInterval::with_precision(p);
  mpfr_t t;
  mpfr_init2(t, p);
  mpfr_set_inf(r.lo(), 1);
  mpfr_set_inf(r.hi(), -1);
  for (mpfr_srcptr a : {x.lo(), x.hi()})
    for (mpfr_srcptr b : {y.lo(), y.hi()}) {
      mul_end(t, a, b, MPFR_RNDD);
      mpfr_min(r.lo(), r.lo(), t, MPFR_RNDD);
      mul_end(t, a, b, MPFR_RNDU);
      mpfr_max(r.hi(), r.hi(), t, MPFR_RNDU);
    }
  mpfr_clear(t);
  return r;
}

// As Interval: a divisor containing 0 gives the hull of the quotient set; [0, 0] gives empty.
MpfrInterval operator/(const MpfrInterval& x, const MpfrInterval& y) {
  if (x.is_empty() || y.is_empty()) return MpfrInterval::empty();
  const int sc = mpfr_sgn(y.lo()), sd = mpfr_sgn(y.hi());
  const int sa = mpfr_sgn(x.lo()), sb = mpfr_sgn(x.hi());
  if (sc == 0 && sd == 0) return MpfrInterval::empty();
  MpfrInterval r = MpfrInterval::with_precision(prec2(x, y));
  auto set = [&](mpfr_srcptr n1, mpfr_srcptr d1, mpfr_srcptr n2, mpfr_srcptr d2) {
    mpfr_div(r.lo(), n1, d1, MPFR_RNDD);
    mpfr_div(r.hi(), n2, d2, MPFR_RNDU);
    return r;
  };
  if (sc > 0) {
    if (sa >= 0) return set(x.lo(), y.hi(), x.hi(), y.lo());
    if (sb <= 0) return set(x.lo(), y.lo(), x.hi(), y.hi());
    return set(x.lo(), y.lo(), x.hi(), y.lo());
  }
  if (sd < 0) {
    if (sa >= 0) return set(x.hi(), y.hi(), x.lo(), y.lo());
    if (sb <= 0) return set(x.hi(), y.lo(), x.lo(), y.hi());
    return set(x.hi(), y.hi(), x.lo(), y.hi());
  }
  if (sa == 0 && sb == 0) return MpfrInterval(0.0);
  mpfr_set_inf(r.lo(), -1);
  mpfr_set_inf(r.hi(), 1);
  if (sc == 0) {  // y = [0, d]
    if (sa >= 0) mpfr_div(r.lo(), x.lo(), y.hi(), MPFR_RNDD);
    if (sb <= 0) mpfr_div(r.hi(), x.hi(), y.hi(), MPFR_RNDU);
  } else if (sd == 0) {  // y = [c, 0]
    if (sa >= 0) mpfr_div(r.hi(), x.lo(), y.lo(), MPFR_RNDU);
    if (sb <= 0) mpfr_div(r.lo(), x.hi(), y.lo(), MPFR_RNDD);
  }
  return r;
}

bool operator==(const MpfrInterval& a, const MpfrInterval& b) {
  return (a.is_empty() && b.is_empty()) ||
         (mpfr_equal_p(a.lo(), b.lo()) && mpfr_equal_p(a.hi(), b.hi()));
}

MpfrInterval sqr(const MpfrInterval& x) {
  if (x.is_empty()) return x;
  MpfrInterval r = MpfrInterval::with_precision(x.precision());
  MpfrInterval m = MpfrInterval::with_precision(x.precision());
  mig_mag(x, m.lo(), m.hi());
  mpfr_sqr(r.lo(), m.lo(), MPFR_RNDD);
  mpfr_sqr(r.hi(), m.hi(), MPFR_RNDU);
  return r;
}

MpfrInterval sqrt(const MpfrInterval& x) { return increasing(x, mpfr_sqrt, 0.0); }

MpfrInterval pow(const MpfrInterval& x, int n) {
  if (x.is_empty()) return x;
  if (n == 0) return MpfrInterval(1.0);
  const unsigned long m = n < 0 ? 0ul - (unsigned long)(long)n : (unsigned long)n;
  MpfrInterval r = MpfrInterval::with_precision(x.precision());
  if (m % 2 == 0) {
    MpfrInterval a = MpfrInterval::with_precision(x.precision());
    mig_mag(x, a.lo(), a.hi());
    mpfr_pow_ui(r.lo(), a.lo(), m, MPFR_RNDD);
    mpfr_pow_ui(r.hi(), a.hi(), m, MPFR_RNDU);
  } else {
    mpfr_pow_ui(r.lo(), x.lo(), m, MPFR_RNDD);
    mpfr_pow_ui(r.hi(), x.hi(), m, MPFR_RNDU);
  }
  return n < 0 ? MpfrInterval(1.0) / r : r;
}

MpfrInterval abs(const MpfrInterval& x) {
  if (x.is_empty()) return x;
  MpfrInterval r = MpfrInterval::with_precision(x.precision());
  mig_mag(x, r.lo(), r.hi());
  return r;
}

MpfrInterval min(const MpfrInterval& x, const MpfrInterval& y) {
  if (x.is_empty() || y.is_empty()) return MpfrInterval::empty();
  MpfrInterval r = MpfrInterval::with_precision(prec2(x, y));
  mpfr_min(r.lo(), x.lo(), y.lo(), MPFR_RNDD);
  mpfr_min(r.hi(), x.hi(), y.hi(), MPFR_RNDU);
  return r;
}
MpfrInterval max(const MpfrInterval& x, const MpfrInterval& y) {
  if (x.is_empty() || y.is_empty()) return MpfrInterval::empty();
  MpfrInterval r = MpfrInterval::with_precision(prec2(x, y));
  mpfr_max(r.lo(), x.lo(), y.lo(), MPFR_RNDD);
  mpfr_max(r.hi(), x.hi(), y.hi(), MPFR_RNDU);
  return r;
}

MpfrInterval exp(const MpfrInterval& x) { return increasing(x, mpfr_exp); }
MpfrInterval expm1(const MpfrInterval& x) { return increasing(x, mpfr_expm1); }
MpfrInterval log(const MpfrInterval& x) {
  MpfrInterval r = increasing(x, mpfr_log, 0.0);
  if (!r.is_empty() && mpfr_inf_p(r.hi()) && mpfr_sgn(r.hi()) < 0) return MpfrInterval::empty();
  return r;
}
MpfrInterval log1p(const MpfrInterval& x) {
  MpfrInterval r = increasing(x, mpfr_log1p, -1.0);
  if (!r.is_empty() && mpfr_inf_p(r.hi()) && mpfr_sgn(r.hi()) < 0) return MpfrInterval::empty();
  return r;
}
MpfrInterval sinh(const MpfrInterval& x) { return increasing(x, mpfr_sinh); }
MpfrInterval tanh(const MpfrInterval& x) { return increasing(x, mpfr_tanh); }
MpfrInterval asinh(const MpfrInterval& x) { return increasing(x, mpfr_asinh); }
MpfrInterval atan(const MpfrInterval& x) { return increasing(x, mpfr_atan); }

MpfrInterval cosh(const MpfrInterval& x) {
  if (x.is_empty()) return x;
  MpfrInterval r = MpfrInterval::with_precision(x.precision());
  MpfrInterval m = MpfrInterval::with_precision(x.precision());
  mig_mag(x, m.lo(), m.hi());
  mpfr_cosh(r.lo(), m.lo(), MPFR_RNDD);
  mpfr_cosh(r.hi(), m.hi(), MPFR_RNDU);
  return r;
}

MpfrInterval pi_enclosure(mpfr_prec_t bits) {
  MpfrInterval r = MpfrInterval::with_precision(bits);
  mpfr_const_pi(r.lo(), MPFR_RNDD);
  mpfr_const_pi(r.hi(), MPFR_RNDU);
  return r;
}

MpfrInterval sin(const MpfrInterval& x) { return periodic(x, mpfr_sin, 1, 3); }
MpfrInterval cos(const MpfrInterval& x) { return periodic(x, mpfr_cos, 0, 2); }

// As Interval's atan2: corners, unless the box meets the negative x-axis from both sides.
MpfrInterval atan2(const MpfrInterval& y, const MpfrInterval& x) {
  if (x.is_empty() || y.is_empty()) return MpfrInterval::empty();
  const mpfr_prec_t p = prec2(x, y);
  MpfrInterval pi = pi_enclosure(p);
  if (mpfr_sgn(x.lo()) < 0 && mpfr_sgn(y.lo()) < 0 && mpfr_sgn(y.hi()) >= 0)
    return hull(-pi, pi);
  MpfrInterval r = MpfrInterval::with_precision(p);
  mpfr_set_inf(r.lo(), 1);
  mpfr_set_inf(r.hi(), -1);
  mpfr_t t, yc, xc;
  mpfr_inits2(p, t, yc, xc, (mpfr_ptr)0);
  for (mpfr_srcptr ye : {y.lo(), y.hi()})
    for (mpfr_srcptr xe : {x.lo(), x.hi()}) {
      if (mpfr_zero_p(ye) && mpfr_zero_p(xe)) continue;
      mpfr_set(yc, ye, MPFR_RNDN);
      mpfr_set(xc, xe, MPFR_RNDN);
      if (mpfr_zero_p(yc)) mpfr_set_zero(yc, 1);  // the real 0: +0
      if (mpfr_zero_p(xc)) mpfr_set_zero(xc, 1);
      mpfr_atan2(t, yc, xc, MPFR_RNDD);
      mpfr_min(r.lo(), r.lo(), t, MPFR_RNDD);
      mpfr_atan2(t, yc, xc, MPFR_RNDU);
      mpfr_max(r.hi(), r.hi(), t, MPFR_RNDU);
    }
  mpfr_clears(t, yc, xc, (mpfr_ptr)0);
  return r;
}

MpfrInterval mid(const MpfrInterval& x) {
  if (x.is_empty()) throw std::invalid_argument("mid of an empty MpfrInterval");
  MpfrInterval m = MpfrInterval::with_precision(x.precision());
  const bool lo_inf = mpfr_inf_p(x.lo()), hi_inf = mpfr_inf_p(x.hi());
  if (lo_inf && hi_inf) {
    mpfr_set_zero(m.lo(), 1);
  } else if (lo_inf) {  // a point <= hi
    if (mpfr_sgn(x.hi()) > 0) mpfr_set_zero(m.lo(), 1);
    else {
      mpfr_mul_2ui(m.lo(), x.hi(), 1, MPFR_RNDD);
      mpfr_sub_ui(m.lo(), m.lo(), 1, MPFR_RNDD);
    }
  } else if (hi_inf) {
    if (mpfr_sgn(x.lo()) < 0) mpfr_set_zero(m.lo(), 1);
    else {
      mpfr_mul_2ui(m.lo(), x.lo(), 1, MPFR_RNDU);
      mpfr_add_ui(m.lo(), m.lo(), 1, MPFR_RNDU);
    }
  } else {
    // Rounding to nearest keeps the midpoint within [lo, hi] (both representable).
    mpfr_add(m.lo(), x.lo(), x.hi(), MPFR_RNDN);
    mpfr_div_2ui(m.lo(), m.lo(), 1, MPFR_RNDN);
    mpfr_max(m.lo(), m.lo(), x.lo(), MPFR_RNDN);
    mpfr_min(m.lo(), m.lo(), x.hi(), MPFR_RNDN);
  }
  mpfr_set(m.hi(), m.lo(), MPFR_RNDN);
  return m;
}

double rad(const MpfrInterval& x) {
  if (x.is_empty()) return 0.0;
  const MpfrInterval m = mid(x);
  mpfr_t a, b;
  mpfr_inits2(x.precision(), a, b, (mpfr_ptr)0);
  mpfr_sub(a, m.lo(), x.lo(), MPFR_RNDU);
  mpfr_sub(b, x.hi(), m.lo(), MPFR_RNDU);
  mpfr_max(a, a, b, MPFR_RNDU);
  const double r = mpfr_get_d(a, MPFR_RNDU);
  mpfr_clears(a, b, (mpfr_ptr)0);
  return r;
}

double width(const MpfrInterval& x) {
  if (x.is_empty()) return 0.0;
  mpfr_t a;
  mpfr_init2(a, x.precision());
  mpfr_sub(a, x.hi(), x.lo(), MPFR_RNDU);
  const double r = mpfr_get_d(a, MPFR_RNDU);
  mpfr_clear(a);
  return r;
}

double mag(const MpfrInterval& x) {
  if (x.is_empty()) return 0.0;
  MpfrInterval m = MpfrInterval::with_precision(x.precision());
  mig_mag(x, m.lo(), m.hi());
  return mpfr_get_d(m.hi(), MPFR_RNDU);
}
double mig(const MpfrInterval& x) {
  if (x.is_empty()) return 0.0;
  MpfrInterval m = MpfrInterval::with_precision(x.precision());
  mig_mag(x, m.lo(), m.hi());
  return mpfr_get_d(m.lo(), MPFR_RNDD);
}

bool contains(const MpfrInterval& x, double v) {
  return mpfr_cmp_d(x.lo(), v) <= 0 && mpfr_cmp_d(x.hi(), v) >= 0 && v == v;
}
bool contains(const MpfrInterval& x, mpfr_srcptr v) {
  return mpfr_lessequal_p(x.lo(), v) && mpfr_lessequal_p(v, x.hi());
}
bool subset(const MpfrInterval& a, const MpfrInterval& b) {
  return a.is_empty() || (mpfr_lessequal_p(b.lo(), a.lo()) && mpfr_lessequal_p(a.hi(), b.hi()));
}
bool interior(const MpfrInterval& a, const MpfrInterval& b) {
  if (a.is_empty()) return true;
  const bool lo_ok = mpfr_less_p(b.lo(), a.lo()) || (mpfr_inf_p(b.lo()) && mpfr_sgn(b.lo()) < 0);
  const bool hi_ok = mpfr_less_p(a.hi(), b.hi()) || (mpfr_inf_p(b.hi()) && mpfr_sgn(b.hi()) > 0);
  return lo_ok && hi_ok;
}

MpfrInterval intersect(const MpfrInterval& a, const MpfrInterval& b) {
  if (a.is_empty() || b.is_empty()) return MpfrInterval::empty();
  MpfrInterval r = MpfrInterval::with_precision(prec2(a, b));
  mpfr_max(r.lo(), a.lo(), b.lo(), MPFR_RNDD);
  mpfr_min(r.hi(), a.hi(), b.hi(), MPFR_RNDU);
  if (r.is_empty()) return MpfrInterval::empty();
  return r;
}
MpfrInterval hull(const MpfrInterval& a, const MpfrInterval& b) {
  if (a.is_empty()) return b;
  if (b.is_empty()) return a;
  MpfrInterval r = MpfrInterval::with_precision(prec2(a, b));
  mpfr_min(r.lo(), a.lo(), b.lo(), MPFR_RNDD);
  mpfr_max(r.hi(), a.hi(), b.hi(), MPFR_RNDU);
  return r;
}

MpfrInterval abs_slope(const MpfrInterval& x) {
  if (x.is_empty()) return x;
  if (mpfr_sgn(x.lo()) > 0) return MpfrInterval(1.0);
  if (mpfr_sgn(x.hi()) < 0) return MpfrInterval(-1.0);
  return MpfrInterval(-1.0, 1.0);
}

double selector_value(const MpfrInterval& x) {
  if (x.is_empty()) return std::numeric_limits<double>::quiet_NaN();
  return mpfr_get_d(mid(x).lo(), MPFR_RNDN);
}

std::ostream& operator<<(std::ostream& os, const MpfrInterval& x) {
  if (x.is_empty()) return os << "[empty]";
  char* s = nullptr;
  mpfr_asprintf(&s, "[%.30RDg, %.30RUg]", x.lo(), x.hi());
  os << s;
  mpfr_free_str(s);
  return os;
}

}  // namespace catena
