// MpfrInterval: inclusion against the 256-bit references at a lower working precision,
// tightness at 256 bits, the precision rules, conventions, and use from templated code.
#include <gtest/gtest.h>

#include <sstream>

#include "catena/interval/dual.hpp"
#include "catena/interval/mpfr_interval.hpp"
#include "reference.hpp"

namespace {

using catena::Interval;
using catena::MpfrInterval;
using namespace catena::test;

constexpr int kCases = 20000;

using MFn = MpfrInterval (*)(const MpfrInterval&);
struct Case {
  const char* name;
  MFn f;
  Mpfr1 ref;
  Profile profile;
};

int ref_sqr(mpfr_ptr r, mpfr_srcptr x, mpfr_rnd_t d) { return mpfr_sqr(r, x, d); }
int ref_abs(mpfr_ptr r, mpfr_srcptr x, mpfr_rnd_t d) { return mpfr_abs(r, x, d); }

bool inside(const Exact& e, const MpfrInterval& f) {
  return !f.is_empty() && f.precision() <= kRefBits && e.inside(f.lo(), f.hi());
}

TEST(MpfrInterval, InclusionAt64Bits) {
  const Profile general{10.0, {}};
  const Profile trig{10.0, {0.0, 1.5707963267948966, 3.141592653589793, 1e6, 1e15}};
  const Profile pos{100.0, {0.0, 1.0, -1.0, 1e-300}};
  const Case cases[] = {
      {"sqr", &catena::sqr, ref_sqr, general},     {"sqrt", &catena::sqrt, mpfr_sqrt, general},
      {"abs", &catena::abs, ref_abs, general},     {"exp", &catena::exp, mpfr_exp, {700.0, {}}},
      {"expm1", &catena::expm1, mpfr_expm1, general}, {"log", &catena::log, mpfr_log, pos},
      {"log1p", &catena::log1p, mpfr_log1p, pos},  {"sinh", &catena::sinh, mpfr_sinh, general},
      {"cosh", &catena::cosh, mpfr_cosh, general}, {"tanh", &catena::tanh, mpfr_tanh, general},
      {"asinh", &catena::asinh, mpfr_asinh, general}, {"atan", &catena::atan, mpfr_atan, general},
      {"sin", &catena::sin, mpfr_sin, trig},       {"cos", &catena::cos, mpfr_cos, trig},
  };
  const MpfrInterval::PrecisionScope bits(64);
  Exact e;
  for (const Case& c : cases) {
    Draw draw(test_seed() + std::hash<std::string>{}(c.name));
    long points = 0, failures = 0;
    for (int i = 0; i < kCases; ++i) {
      const Interval x = draw.interval(c.profile);
      const MpfrInterval f = c.f(MpfrInterval(x));
      const double pts[3] = {x.lo() + 0.0, x.hi() + 0.0, draw.point(x, c.profile)};
      for (int k = 0; k < (x.is_point() ? 1 : 3); ++k) {
        e.eval(c.ref, pts[k]);
        if (e.is_nan()) continue;
        ++points;
        if (!inside(e, f) && ++failures <= 5)
          ADD_FAILURE() << std::hexfloat << c.name << "(" << pts[k] << ") not in " << f;
      }
    }
    std::cout << "[ cases    ] MpfrInterval " << c.name << ": " << kCases << " intervals, " << points
              << " exact values\n";
    EXPECT_EQ(failures, 0) << c.name;
  }
}

TEST(MpfrInterval, ArithmeticAndAtan2Inclusion) {
  const MpfrInterval::PrecisionScope bits(60);
  Draw draw(test_seed() + 5);
  const Profile general{10.0, {}};
  Exact e;
  long failures = 0;
  const Mpfr2 refs[] = {mpfr_add, mpfr_sub, mpfr_mul, mpfr_div, mpfr_atan2};
  for (int i = 0; i < kCases; ++i) {
    const Interval x = draw.interval(general), y = draw.interval(general);
    const MpfrInterval mx(x), my(y);
    const MpfrInterval r[] = {mx + my, mx - my, mx * my, mx / my, atan2(mx, my)};
    const double px = draw.point(x, general), py = draw.point(y, general);
    for (int k = 0; k < 5; ++k) {
      if ((k == 3 && py == 0.0) || (k == 4 && px == 0.0 && py == 0.0)) continue;
      e.eval(refs[k], px, py);
      if (e.is_nan()) continue;
      if (!inside(e, r[k]) && ++failures <= 5)
        ADD_FAILURE() << std::hexfloat << "op " << k << " (" << px << ", " << py << ") not in " << r[k];
    }
  }
  EXPECT_EQ(failures, 0);
}

TEST(MpfrInterval, PointEnclosuresAreTightAt256Bits) {
  const MpfrInterval x(0.7), y(3.0);
  for (const MpfrInterval& f : {exp(x), log(y), sin(y), cos(x), atan(x), asinh(x), x / y,
                                 sqrt(y), atan2(x, y), pow(x, -3), sinh(x), cosh(x)}) {
    mpfr_t rel;
    mpfr_init2(rel, 64);
    mpfr_sub(rel, f.hi(), f.lo(), MPFR_RNDU);
    mpfr_div(rel, rel, f.hi(), MPFR_RNDU);
    EXPECT_LE(mpfr_get_d(rel, MPFR_RNDU), std::ldexp(1.0, -254)) << f;
    mpfr_clear(rel);
  }
}

TEST(MpfrInterval, PrecisionRules) {
  EXPECT_EQ(MpfrInterval::default_precision(), 256);
  {
    const MpfrInterval::PrecisionScope s(100);
    EXPECT_EQ(MpfrInterval(1.0).precision(), 100);
    const MpfrInterval a(1.0);
    MpfrInterval::set_default_precision(300);
    const MpfrInterval b(2.0);
    EXPECT_EQ((a + b).precision(), 300);  // the larger of the operands
    EXPECT_EQ(sin(a).precision(), 100);
  }
  EXPECT_EQ(MpfrInterval::default_precision(), 256);
  EXPECT_THROW(MpfrInterval::set_default_precision(0), std::invalid_argument);
  // Below 53 bits a double is enclosed, not rounded.
  const MpfrInterval::PrecisionScope s(20);
  const MpfrInterval t(0.1);
  EXPECT_LT(mpfr_cmp_d(t.lo(), 0.1), 0);
  EXPECT_GT(mpfr_cmp_d(t.hi(), 0.1), 0);
}

TEST(MpfrInterval, Conventions) {
  const MpfrInterval one(1.0), zero(0.0);
  EXPECT_TRUE((one / zero).is_empty());
  EXPECT_TRUE(catena::to_interval(one / MpfrInterval(-1.0, 1.0)) == Interval::entire());
  const MpfrInterval h = MpfrInterval(1.0, 2.0) / MpfrInterval(0.0, 1.0);
  EXPECT_EQ(catena::to_interval(h), Interval(1.0, catena::rounding::kInf));
  EXPECT_TRUE((MpfrInterval(0.0) * MpfrInterval::entire()) == MpfrInterval(0.0));
  EXPECT_TRUE(log(MpfrInterval(-2.0, -1.0)).is_empty());
  EXPECT_TRUE(log(zero).is_empty());
  EXPECT_TRUE(sqrt(MpfrInterval(-1.0)).is_empty());
  EXPECT_TRUE(sqrt(MpfrInterval(-1.0, 4.0)) == MpfrInterval(0.0, 2.0));
  EXPECT_TRUE((MpfrInterval::empty() + one).is_empty());
  EXPECT_TRUE(catena::subset(MpfrInterval::empty(), one));
  EXPECT_TRUE(catena::interior(MpfrInterval(1.0, 2.0), MpfrInterval::entire()));
  EXPECT_TRUE(catena::to_interval(sin(MpfrInterval(0.0, 10.0))) == Interval(-1.0, 1.0));
  EXPECT_TRUE(catena::to_interval(cos(MpfrInterval(1e30))) == Interval(-1.0, 1.0));
  const MpfrInterval d(std::string("0.1"));
  EXPECT_TRUE(catena::contains(d, 0.1) || mpfr_cmp_d(d.lo(), 0.1) > 0 || mpfr_cmp_d(d.hi(), 0.1) < 0);
  EXPECT_LT(catena::width(d), 1e-70);
  EXPECT_THROW(MpfrInterval(std::string("zero point one")), std::invalid_argument);
  const MpfrInterval m = catena::mid(MpfrInterval(1.0, 2.0));
  EXPECT_EQ(mpfr_get_d(m.lo(), MPFR_RNDN), 1.5);
  EXPECT_EQ(catena::rad(MpfrInterval(1.0, 2.0)), 0.5);
  EXPECT_EQ(catena::selector_value(MpfrInterval(1.0, 2.0)), 1.5);
  EXPECT_TRUE(catena::contains(catena::mid(MpfrInterval(-catena::rounding::kInf, -5.0)), -11.0));
}

// The same templated source runs with Interval, MpfrInterval and their duals.
template <class T>
T model(const T& x, const T& y) {
  using std::asinh; using std::sqrt; using catena::sqr;
  return asinh(x * y) / sqrt(1.0 + sqr(y)) + 2.0 * pow(x, 3) - y;
}

TEST(MpfrInterval, PlugsIntoTemplatedCode) {
  const Interval xi(0.5, 0.6), yi(-1.0, 2.0);
  const MpfrInterval xm(xi), ym(yi);
  const Interval fi = model(xi, yi);
  const MpfrInterval fm = model(xm, ym);
  // Both enclose the same range; the MPFR one is no wider (up to the double roundings).
  EXPECT_TRUE(catena::subset(catena::to_interval(fm), catena::inflate(fi, 1e-15)));
  using D = catena::Dual<MpfrInterval, 2>;
  const D dx = D::variable(MpfrInterval(0.5), 0), dy = D::variable(MpfrInterval(2.0), 1);
  const D f = model(dx, dy);
  using DI = catena::Dual<Interval, 2>;
  const DI g = model(DI::variable(Interval(0.5), 0), DI::variable(Interval(2.0), 1));
  for (int k = 0; k < 2; ++k) EXPECT_TRUE(catena::subset(catena::to_interval(f.v[k]), g.v[k]));
  EXPECT_TRUE(catena::subset(catena::to_interval(f.a), g.a));
}

}  // namespace
