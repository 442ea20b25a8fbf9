// Inclusion and tightness of every Interval function against MPFR at 256 bits.
//
// For each function, kCases random argument intervals aimed at edge cases; for each, the exact
// value of f at the endpoints and at a random interior point must lie in F(X). Point arguments
// must give enclosures no wider than the documented bound (2 ulp for + - * / sqrt, 2 k + 1 ulp
// for a libm function widened by k ulps).
#include <gtest/gtest.h>

#include <sstream>

#include "catena/interval/interval.hpp"
#include "reference.hpp"

namespace {

using catena::Interval;
using namespace catena::test;
namespace lu = catena::libm_ulps;

constexpr int kCases = 100000;

struct Tally {
  long cases = 0, points = 0, tight_checked = 0, failures = 0;
  std::uint64_t worst_ulps = 0;
};

void report(const std::string& name, const Tally& t) {
  ::testing::Test::RecordProperty("cases_" + name, std::to_string(t.cases));
  ::testing::Test::RecordProperty("points_" + name, std::to_string(t.points));
  std::cout << "[ cases    ] " << name << ": " << t.cases << " intervals, " << t.points
            << " exact values checked, " << t.tight_checked << " point widths (worst "
            << t.worst_ulps << " ulp)\n";
}

std::string show(const Interval& x) {
  std::ostringstream s;
  s << std::hexfloat << x;
  return s.str();
}

void fail(Tally& t, const std::string& what) {
  if (++t.failures <= 5) ADD_FAILURE() << what;
}

// Width check for a point argument; bound < 0: none.
void tightness(Tally& t, const std::string& name, const Interval& f, int bound, const std::string& arg) {
  if (bound < 0 || f.is_empty() || !std::isfinite(f.lo()) || !std::isfinite(f.hi())) return;
  ++t.tight_checked;
  const std::uint64_t d = ulp_distance(f.lo(), f.hi());
  t.worst_ulps = std::max(t.worst_ulps, d);
  if (d > std::uint64_t(bound))
    fail(t, name + "(" + arg + ") = " + show(f) + " is " + std::to_string(d) + " ulp wide > " +
                std::to_string(bound));
}

struct Unary {
  std::string name;
  Interval (*f)(const Interval&);
  Mpfr1 ref;
  Profile profile;
  int ulps;                  // tightness bound for point arguments
  double tight_limit = kInf; // |x| beyond which no tightness is promised (sin, cos)
};

void run_unary(const Unary& u, std::uint64_t seed) {
  Draw draw(seed);
  Tally t;
  Exact e;
  for (int i = 0; i < kCases; ++i) {
    const Interval x = draw.interval(u.profile);
    const Interval f = u.f(x);
    ++t.cases;
    if (f.lo() != f.lo() || f.hi() != f.hi()) fail(t, u.name + show(x) + " has a NaN bound");
    double pts[3] = {x.lo() + 0.0, x.hi() + 0.0, draw.point(x, u.profile)};
    const int n = x.is_point() ? 1 : i % 2 ? 2 : 3;  // an interior point every other case
    for (int k = 0; k < n; ++k) {
      e.eval(u.ref, pts[k]);
      if (e.is_nan()) continue;  // outside the domain
      ++t.points;
      if (!e.inside(f)) {
        std::ostringstream s;
        s << std::hexfloat << u.name << "(" << pts[k] << ") = " << e.approx() << " not in "
          << u.name << show(x) << " = " << f;
        fail(t, s.str());
      }
    }
    if (x.is_point() && std::fabs(x.lo()) <= u.tight_limit) {
      std::ostringstream a;
      a << std::hexfloat << x.lo();
      tightness(t, u.name, f, u.ulps, a.str());
    }
  }
  report(u.name, t);
  EXPECT_EQ(t.failures, 0) << u.name;
  EXPECT_GE(t.points, kCases / 2) << u.name;
}

struct Binary {
  std::string name;
  Interval (*f)(const Interval&, const Interval&);
  Mpfr2 ref;
  Profile px, py;
  int ulps;
  bool skip_zero_y = false;  // division: y = 0 is no real argument
  bool skip_origin = false;  // atan2: (0, 0) has no angle
};

void run_binary(const Binary& b, std::uint64_t seed) {
  Draw draw(seed);
  Tally t;
  Exact e;
  for (int i = 0; i < kCases; ++i) {
    const Interval x = draw.interval(b.px), y = draw.interval(b.py);
    const Interval f = b.f(x, y);
    ++t.cases;
    if (f.lo() != f.lo() || f.hi() != f.hi()) fail(t, b.name + show(x) + show(y) + " has NaN");
    const double xs[3] = {x.lo() + 0.0, x.hi() + 0.0, draw.point(x, b.px)};
    const double ys[3] = {y.lo() + 0.0, y.hi() + 0.0, draw.point(y, b.py)};
    // Even cases: the four corners; odd ones: a random pair and two random corners.
    const int c1 = draw.integer(0, 3), c2 = draw.integer(0, 3);
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) {
        if ((j < 2 && k == 2) || (j == 2 && k < 2)) continue;
        if (i % 2 && j < 2 && 2 * j + k != c1 && 2 * j + k != c2) continue;
        if (i % 2 == 0 && j == 2) continue;
        if (b.skip_zero_y && ys[k] == 0.0) continue;
        if (b.skip_origin && xs[j] == 0.0 && ys[k] == 0.0) continue;
        e.eval(b.ref, xs[j], ys[k]);
        if (e.is_nan()) continue;  // 0 * inf, inf - inf, atan2(0, 0): no real value
        ++t.points;
        if (!e.inside(f)) {
          std::ostringstream s;
          s << std::hexfloat << b.name << "(" << xs[j] << ", " << ys[k] << ") = " << e.approx()
            << " not in " << b.name << "(" << x << ", " << y << ") = " << f;
          fail(t, s.str());
        }
      }
    if (x.is_point() && y.is_point()) {
      std::ostringstream a;
      a << std::hexfloat << x.lo() << ", " << y.lo();
      tightness(t, b.name, f, b.ulps, a.str());
    }
  }
  report(b.name, t);
  EXPECT_EQ(t.failures, 0) << b.name;
  EXPECT_GE(t.points, kCases) << b.name;
}

// MPFR wrappers with the same signature as the others.
int ref_sqr(mpfr_ptr r, mpfr_srcptr x, mpfr_rnd_t d) { return mpfr_sqr(r, x, d); }
int ref_abs(mpfr_ptr r, mpfr_srcptr x, mpfr_rnd_t d) { return mpfr_abs(r, x, d); }
int ref_atan2(mpfr_ptr r, mpfr_srcptr x, mpfr_srcptr y, mpfr_rnd_t d) {
  return mpfr_atan2(r, x, y, d);  // x is the first argument of atan2(y, x): ordinate
}

using Fn1 = Interval (*)(const Interval&);
using Fn2 = Interval (*)(const Interval&, const Interval&);

Interval add(const Interval& x, const Interval& y) { return x + y; }
Interval sub(const Interval& x, const Interval& y) { return x - y; }
Interval mul(const Interval& x, const Interval& y) { return x * y; }
Interval div(const Interval& x, const Interval& y) { return x / y; }

const double kHalfPi = 1.5707963267948966;
const Profile kGeneral{10.0, {}};
const Profile kTrig{10.0, {0.0, kHalfPi, -kHalfPi, 2 * kHalfPi, 3 * kHalfPi, 4 * kHalfPi,
                           -4 * kHalfPi, 1e6, 1e15, 355.0, 103993.0, 0x1p50}};
const Profile kExp{700.0, {0.0, 709.782712893384, -745.1332191019412, -708.4, 1e-300}};
const Profile kLog{100.0, {0.0, 1.0, -1.0, 1e-300, 0x1p-1074, 0x1p1023}};
const Profile kAcosh{100.0, {1.0, 1.5, 1e300}};
const Profile kUnit{1.0, {-1.0, 1.0, 0.0, 0.5, -0.5}};

class Inclusion : public ::testing::Test {};

#define UNARY_TEST(NAME, FN, REF, PROFILE, ULPS, ...)                                   \
  TEST(Inclusion, NAME) {                                                              \
    run_unary({#NAME, static_cast<Fn1>(FN), REF, PROFILE, ULPS, ##__VA_ARGS__}, test_seed() + __LINE__); \
  }

UNARY_TEST(sqr, &catena::sqr, ref_sqr, kGeneral, 2)
UNARY_TEST(sqrt, &catena::sqrt, mpfr_sqrt, kGeneral, 2)
UNARY_TEST(abs, &catena::abs, ref_abs, kGeneral, 0)
UNARY_TEST(exp, &catena::exp, mpfr_exp, kExp, 2 * lu::exp + 1)
UNARY_TEST(expm1, &catena::expm1, mpfr_expm1, kExp, 2 * lu::expm1 + 1)
UNARY_TEST(log, &catena::log, mpfr_log, kLog, 2 * lu::log + 1)
UNARY_TEST(log1p, &catena::log1p, mpfr_log1p, kLog, 2 * lu::log1p + 1)
UNARY_TEST(sinh, &catena::sinh, mpfr_sinh, kExp, 2 * lu::sinh + 1)
UNARY_TEST(cosh, &catena::cosh, mpfr_cosh, kExp, 2 * lu::cosh + 1)
UNARY_TEST(tanh, &catena::tanh, mpfr_tanh, kGeneral, 2 * lu::tanh + 1)
UNARY_TEST(asinh, &catena::asinh, mpfr_asinh, kGeneral, 2 * lu::asinh + 1)
UNARY_TEST(acosh, &catena::acosh, mpfr_acosh, kAcosh, 2 * lu::acosh + 1)
UNARY_TEST(atanh, &catena::atanh, mpfr_atanh, kUnit, 2 * lu::atanh + 1)
UNARY_TEST(atan, &catena::atan, mpfr_atan, kGeneral, 2 * lu::atan + 1)
UNARY_TEST(asin, &catena::asin, mpfr_asin, kUnit, 2 * lu::asin + 1)
UNARY_TEST(acos, &catena::acos, mpfr_acos, kUnit, 2 * lu::acos + 1)
UNARY_TEST(tan, &catena::tan, mpfr_tan, kTrig, 2 * lu::tan + 1, kHalfPi / 2)
UNARY_TEST(sin, &catena::sin, mpfr_sin, kTrig, 2 * lu::sin + 1, 0x1p20)
UNARY_TEST(cos, &catena::cos, mpfr_cos, kTrig, 2 * lu::cos + 1, 0x1p20)

#define BINARY_TEST(NAME, FN, REF, PX, PY, ULPS, ...)                                       \
  TEST(Inclusion, NAME) {                                                                  \
    run_binary({#NAME, static_cast<Fn2>(FN), REF, PX, PY, ULPS, ##__VA_ARGS__}, test_seed() + __LINE__); \
  }

BINARY_TEST(add, add, mpfr_add, kGeneral, kGeneral, 2)
BINARY_TEST(sub, sub, mpfr_sub, kGeneral, kGeneral, 2)
BINARY_TEST(mul, mul, mpfr_mul, kGeneral, kGeneral, 2)
BINARY_TEST(div, div, mpfr_div, kGeneral, kGeneral, 2, true)
BINARY_TEST(atan2, &catena::atan2, ref_atan2, kGeneral, kGeneral, 2 * lu::atan2 + 1, false, true)
BINARY_TEST(min, &catena::min, mpfr_min, kGeneral, kGeneral, 0)
BINARY_TEST(max, &catena::max, mpfr_max, kGeneral, kGeneral, 0)

// Integer powers, n in [-9, 9]: point width grows with the number of directed products.
TEST(Inclusion, pow) {
  Draw draw(test_seed() + 7);
  Tally t;
  Exact e;
  for (int i = 0; i < kCases; ++i) {
    const int n = draw.integer(-9, 9);
    const Interval x = draw.interval(kGeneral);
    const Interval f = catena::pow(x, n);
    ++t.cases;
    const double pts[3] = {x.lo() + 0.0, x.hi() + 0.0, draw.point(x, kGeneral)};
    for (int k = 0; k < (x.is_point() ? 1 : 3); ++k) {
      if (n < 0 && pts[k] == 0.0) continue;  // no real value
      mpfr_t a;
      mpfr_init2(a, 64);
      mpfr_set_d(a, pts[k], MPFR_RNDN);
      e.set_ternary(mpfr_pow_si(e.value(), a, n, MPFR_RNDN));
      mpfr_clear(a);
      if (e.is_nan()) continue;
      ++t.points;
      if (!e.inside(f)) {
        std::ostringstream s;
        s << std::hexfloat << "pow(" << pts[k] << ", " << n << ") not in " << f;
        fail(t, s.str());
      }
    }
    if (x.is_point()) tightness(t, "pow", f, 4 * std::abs(n) + 2, std::to_string(n));
  }
  report("pow", t);
  EXPECT_EQ(t.failures, 0);
}

}  // namespace
