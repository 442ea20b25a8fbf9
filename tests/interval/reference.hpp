// Exact reference values for the interval tests, from MPFR at 256 bits, and the random draws
// that aim at edge cases (0, +-tiny, subnormal, +-huge, +-inf, straddling 0, point intervals).
#pragma once

#include <mpfr.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "catena/interval/interval.hpp"

namespace catena::test {

inline constexpr mpfr_prec_t kRefBits = 256;
inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr double kMax = std::numeric_limits<double>::max();

using Mpfr1 = int (*)(mpfr_ptr, mpfr_srcptr, mpfr_rnd_t);
using Mpfr2 = int (*)(mpfr_ptr, mpfr_srcptr, mpfr_srcptr, mpfr_rnd_t);

// f(x) rounded to nearest at 256 bits, with MPFR's ternary value (the sign of v - exact), which
// makes the comparison with a double bound exact: v < b implies exact < b at this precision.
class Exact {
 public:
  Exact() { mpfr_init2(v_, kRefBits); }
  ~Exact() { mpfr_clear(v_); }
  Exact(const Exact&) = delete;
  Exact& operator=(const Exact&) = delete;

  mpfr_ptr value() { return v_; }
  mpfr_srcptr value() const { return v_; }
  void set_ternary(int t) { ternary_ = t; pole_ = false; }
  // No real value: outside the domain (NaN) or at a pole (log 0, atanh 1: MPFR's divide-by-zero).
  bool is_nan() const { return mpfr_nan_p(v_) || pole_; }

  // Is the exact value in F?
  bool inside(const Interval& f) const {
    if (is_nan() || f.is_empty()) return false;
    const int clo = mpfr_cmp_d(v_, f.lo()), chi = mpfr_cmp_d(v_, f.hi());
    const bool lo_ok = clo > 0 || (clo == 0 && ternary_ <= 0);
    const bool hi_ok = chi < 0 || (chi == 0 && ternary_ >= 0);
    return lo_ok && hi_ok;
  }
  // Is the exact value in [lo, hi] (MPFR bounds of at most 256 bits)?
  bool inside(mpfr_srcptr lo, mpfr_srcptr hi) const {
    if (is_nan() || !mpfr_lessequal_p(lo, hi)) return false;
    const int clo = mpfr_cmp(v_, lo), chi = mpfr_cmp(v_, hi);
    return (clo > 0 || (clo == 0 && ternary_ <= 0)) && (chi < 0 || (chi == 0 && ternary_ >= 0));
  }
  double approx() const { return mpfr_get_d(v_, MPFR_RNDN); }

  void eval(Mpfr1 f, double x) {
    mpfr_t a;
    mpfr_init2(a, 64);
    mpfr_set_d(a, x, MPFR_RNDN);
    mpfr_clear_divby0();
    ternary_ = f(v_, a, MPFR_RNDN);
    pole_ = mpfr_divby0_p();
    mpfr_clear(a);
  }
  void eval(Mpfr2 f, double x, double y) {
    mpfr_t a, b;
    mpfr_init2(a, 64);
    mpfr_init2(b, 64);
    mpfr_set_d(a, x, MPFR_RNDN);
    mpfr_set_d(b, y, MPFR_RNDN);
    mpfr_clear_divby0();
    ternary_ = f(v_, a, b, MPFR_RNDN);
    pole_ = mpfr_divby0_p();
    mpfr_clear(a);
    mpfr_clear(b);
  }

 private:
  mpfr_t v_;
  int ternary_ = 0;
  bool pole_ = false;
};

// Number of doubles strictly between... i.e. the distance in ulps from a to b (a <= b finite).
inline std::uint64_t ulp_distance(double a, double b) {
  auto ord = [](double x) {
    const auto u = std::bit_cast<std::int64_t>(x);
    return u < 0 ? std::int64_t(0x8000000000000000ull) - u : u;  // monotone in x, -0 == +0
  };
  return std::uint64_t(ord(b) - ord(a));
}

// Seed: CATENA_TEST_SEED if set, else random (printed, so that a failure can be replayed).
inline std::uint64_t test_seed() {
  static const std::uint64_t seed = [] {
    const char* s = std::getenv("CATENA_TEST_SEED");
    const std::uint64_t v = s ? std::strtoull(s, nullptr, 10) : std::random_device{}();
    std::cout << "[ seed     ] CATENA_TEST_SEED=" << v << "\n";
    return v;
  }();
  return seed;
}

// Where a function is interesting: a typical scale and special points (e.g. multiples of pi/2).
struct Profile {
  double scale = 10.0;
  std::vector<double> specials;
};

class Draw {
 public:
  explicit Draw(std::uint64_t seed) : rng_(seed) {}
  std::mt19937_64& rng() { return rng_; }
  double uniform() { return std::uniform_real_distribution<double>(0.0, 1.0)(rng_); }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }

  // A double aimed at edge cases.
  double scalar(const Profile& p) {
    const double sign = integer(0, 1) ? 1.0 : -1.0;
    switch (integer(0, 19)) {
      case 0: return 0.0;
      case 1: return sign * std::numeric_limits<double>::denorm_min() * integer(1, 4);
      case 2: return sign * std::bit_cast<double>(rng_() & 0x000fffffffffffffull);  // subnormal
      case 3: return sign * std::numeric_limits<double>::min() * (1.0 + uniform());
      case 4: return sign * std::exp2(-1074.0 + 800.0 * uniform());                // tiny
      case 5: return sign * std::exp2(300.0 + 723.9 * uniform());                  // huge
      case 6: return sign * kMax;
      case 7: return sign * kInf;
      case 8: return sign * std::exp2(-1074.0 + 2097.0 * uniform());               // any binade
      case 9: return sign * (1.0 + std::ldexp(uniform(), -integer(1, 52)));
      case 10:
      case 11: {
        if (p.specials.empty()) return sign * p.scale * uniform();
        const double s = p.specials[integer(0, int(p.specials.size()) - 1)];
        const int k = integer(-3, 3);  // a few ulps away from the special point
        double x = s;
        for (int i = 0; i < std::abs(k); ++i) x = k > 0 ? std::nextafter(x, kInf) : std::nextafter(x, -kInf);
        return x;
      }
      default: return sign * p.scale * uniform();
    }
  }

  // An interval aimed at edge cases; never [inf, inf].
  Interval interval(const Profile& p) {
    const int kind = integer(0, 19);
    double a = scalar(p), b = scalar(p);
    if (kind < 5) return Interval(std::isinf(a) ? std::copysign(kMax, a) : a);  // point
    if (kind < 11) return Interval::hull(a, b);
    if (kind < 14) return Interval::hull(-std::fabs(a), std::fabs(b));      // straddles 0
    if (kind < 17) {                                                          // a few ulps wide
      if (std::isinf(a)) a = std::copysign(kMax, a);
      double c = a;
      for (int i = integer(1, 6); i > 0; --i) c = std::nextafter(c, kInf);
      return Interval(a, std::min(c, kMax));
    }
    if (kind == 17) return Interval(-kInf, std::isinf(a) ? 0.0 : a);
    if (kind == 18) return Interval(std::isinf(a) ? 0.0 : a, kInf);
    return Interval::entire();
  }

  // A point of X (X non-empty).
  double point(const Interval& x, const Profile& p) {
    const double lo = x.lo(), hi = x.hi();
    double v;
    if (std::isfinite(lo) && std::isfinite(hi)) {
      const double u = uniform();
      v = lo * (1.0 - u) + hi * u;  // no overflow: a convex combination of two doubles
      if (integer(0, 3) == 0 && lo < 0.0 && hi > 0.0) v = integer(0, 1) ? 0.0 : v;
    } else {
      double s = std::fabs(scalar(p));
      if (std::isinf(s)) s = kMax;
      if (std::isfinite(lo)) v = lo + s;
      else if (std::isfinite(hi)) v = hi - s;
      else v = integer(0, 1) ? s : -s;
    }
    return std::clamp(v, lo, hi) + 0.0;  // +0.0: the real 0 has no sign
  }

 private:
  std::mt19937_64 rng_;
};

}  // namespace catena::test
