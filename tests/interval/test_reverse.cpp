// Reverse operations never remove a point that satisfies the constraint, and do contract.
#include <gtest/gtest.h>

#include <functional>

#include "catena/interval/reverse.hpp"
#include "reference.hpp"

namespace {

using catena::Interval;
using namespace catena::test;

constexpr int kCases = 100000;

const Profile kProfile{10.0, {0.0, 1.0, -1.0, 1.5707963267948966, 3.141592653589793, 1e-300}};

// A constraint z = f(x, y): forward (on intervals) and backward.
struct Constraint {
  std::string name;
  std::function<Interval(const Interval&, const Interval&)> forward;
  std::function<bool(const Interval&, Interval&, Interval&)> backward;
};

// Random boxes X, Y, points x in X, y in Y, and Z either containing f([x], [y]) (hence the exact
// f(x, y)) or random; whenever f([x], [y]) lies in Z, (x, y) must survive the contraction.
void run(const Constraint& c, std::uint64_t seed, int cases = kCases) {
  Draw draw(seed);
  long checked = 0, failures = 0, contracted = 0;
  for (int i = 0; i < cases; ++i) {
    const Interval x0 = draw.interval(kProfile), y0 = draw.interval(kProfile);
    const double x = draw.point(x0, kProfile), y = draw.point(y0, kProfile);
    if (!std::isfinite(x) || !std::isfinite(y)) continue;
    const Interval fp = c.forward(Interval(x), Interval(y));
    if (fp.is_empty()) continue;  // (x, y) outside the domain
    Interval z = i % 3 ? hull(fp, draw.interval(kProfile)) : draw.interval(kProfile);
    if (i % 5 == 0) z = inflate(fp, 0.0, 1e-12);
    if (!subset(fp, z)) continue;
    Interval xs = x0, ys = y0;
    c.backward(z, xs, ys);
    ++checked;
    if (!subset(xs, x0) || !subset(ys, y0)) {
      if (++failures <= 5) ADD_FAILURE() << c.name << " widened a box";
    }
    if (!(catena::contains(xs, x) && catena::contains(ys, y))) {
      if (++failures <= 5)
        ADD_FAILURE() << std::hexfloat << c.name << ": (" << x << ", " << y << ") with value "
                      << fp << " in Z = " << z << " removed: X " << x0 << " -> " << xs << ", Y "
                      << y0 << " -> " << ys;
    }
    if (!(xs == x0) || !(ys == y0)) ++contracted;
  }
  std::cout << "[ cases    ] bwd_" << c.name << ": " << checked << " points checked, "
            << contracted << " contractions\n";
  ::testing::Test::RecordProperty("cases_bwd_" + c.name, std::to_string(checked));
  EXPECT_EQ(failures, 0);
  EXPECT_GE(checked, cases / 4);
  if (c.name != "pow0") {  // x^0 = 1 constrains nothing
    EXPECT_GT(contracted, checked / 20) << "the contractor hardly ever contracts";
  }
}

using B = std::function<bool(const Interval&, Interval&)>;
using F = std::function<Interval(const Interval&)>;
// Unary constraints as binary ones that ignore y.
Constraint unary(const std::string& name, F f, B b) {
  return {name, [f](const Interval& x, const Interval&) { return f(x); },
          [b](const Interval& z, Interval& x, Interval&) { return b(z, x); }};
}

#define BWD1(NAME)                                                                        \
  TEST(Reverse, NAME) {                                                                   \
    run(unary(#NAME, [](const Interval& x) { return catena::NAME(x); },                  \
              [](const Interval& z, Interval& x) { return catena::bwd_##NAME(z, x); }), \
        test_seed() + __LINE__);                                                          \
  }

BWD1(abs)
BWD1(sqr)
BWD1(sqrt)
BWD1(exp)
BWD1(expm1)
BWD1(log)
BWD1(log1p)
BWD1(sinh)
BWD1(cosh)
BWD1(tanh)
BWD1(asinh)
BWD1(atan)
BWD1(sin)
BWD1(cos)

TEST(Reverse, neg) {
  run(unary("neg", [](const Interval& x) { return -x; }, catena::bwd_neg), test_seed() + 1);
}

#define BWD2(NAME, EXPR)                                                                 \
  TEST(Reverse, NAME) {                                                                  \
    run({#NAME, [](const Interval& x, const Interval& y) { return EXPR; },               \
         [](const Interval& z, Interval& x, Interval& y) { return catena::bwd_##NAME(z, x, y); }}, \
        test_seed() + __LINE__);                                                         \
  }

BWD2(add, x + y)
BWD2(sub, x - y)
BWD2(mul, x* y)
BWD2(div, x / y)
BWD2(min, catena::min(x, y))
BWD2(max, catena::max(x, y))
BWD2(atan2, catena::atan2(x, y))  // z = atan2(x, y): bwd_atan2(Z, first, second)

TEST(Reverse, pow) {
  for (int n = -5; n <= 5; ++n)
    run({"pow" + std::to_string(n), [n](const Interval& x, const Interval&) { return catena::pow(x, n); },
         [n](const Interval& z, Interval& x, Interval&) { return catena::bwd_pow(z, x, n); }},
        test_seed() + 100 + n, kCases / 4);
}

// The contractors do what they are for, on cases worked by hand.
TEST(Reverse, ContractsKnownCases) {
  Interval x(-10, 10), y(0, 0.5);
  EXPECT_TRUE(catena::bwd_add(Interval(0, 1), x, y));
  EXPECT_TRUE(catena::subset(x, Interval(-0.5, 1)));
  EXPECT_TRUE(catena::contains(x, -0.5) && catena::contains(x, 1.0));

  x = Interval(-10, 10);
  EXPECT_TRUE(catena::bwd_sqr(Interval(4, 9), x));
  EXPECT_TRUE(catena::subset(x, Interval(-3.0000001, 3.0000001)));
  Interval xp(0, 10);
  EXPECT_TRUE(catena::bwd_sqr(Interval(4, 9), xp));
  EXPECT_TRUE(catena::subset(xp, Interval(1.9999999, 3.0000001)));

  x = Interval(-100, 100);
  EXPECT_TRUE(catena::bwd_asinh(Interval(1, 2), x));
  EXPECT_TRUE(catena::subset(x, Interval(1.175, 3.627)));

  x = Interval(0, 1);
  EXPECT_FALSE(catena::bwd_exp(Interval(-2, -1), x));
  EXPECT_TRUE(x.is_empty());

  x = Interval(1, 2);
  y = Interval(-1, 1);
  EXPECT_FALSE(catena::bwd_mul(Interval(4, 6), x, y));  // y = z / x in [2, 6] ∩ [-1, 1] = empty
  EXPECT_TRUE(y.is_empty());
  x = Interval(1, 2);
  y = Interval(-1, 5);
  EXPECT_TRUE(catena::bwd_mul(Interval(4, 6), x, y));
  EXPECT_TRUE(catena::subset(y, Interval(2, 5)) && catena::contains(y, 2.0)) << y;

  x = Interval(0, 7);  // sin x = 1 within [0, 7]: x = pi/2 only
  EXPECT_TRUE(catena::bwd_sin(Interval(1.0), x));
  EXPECT_TRUE(catena::subset(x, Interval(1.57, 1.5708))) << x;

  x = Interval(-1, 10);
  EXPECT_TRUE(catena::bwd_pow(Interval(8, 27), x, 3));
  EXPECT_TRUE(catena::subset(x, Interval(1.9999999, 3.0000001))) << x;
  EXPECT_TRUE(catena::contains(x, 2.0) && catena::contains(x, 3.0));
}

}  // namespace
