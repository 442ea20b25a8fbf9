// Dual numbers: derivatives of random smooth compositions agree with MPFR finite differences;
// Dual<Interval> over a box encloses the exact derivatives (Dual<MpfrInterval> at points) and
// Dual<double> at points of the box; the nested Dual<Dual<Interval>> encloses the Hessian.
#include <gtest/gtest.h>

#include <array>
#include <memory>

#include "catena/interval/dual.hpp"
#include "catena/interval/mpfr_interval.hpp"
#include "reference.hpp"

namespace {

using catena::Dual;
using catena::Interval;
using catena::MpfrInterval;
using namespace catena::test;

constexpr int N = 3;

// A random expression tree over x0, x1, x2 from smooth operations defined on all of R^3.
struct Node {
  enum Op { Var, Const, Add, Sub, Mul, Div, Sin, Cos, Atan, Tanh, Asinh, Sinh, ExpTanh, SqrtQ,
            LogQ, Log1pQ, Expm1T, CoshT, Atan2Q, Pow3, Sqr, Exp, kOps } op;
  int var = 0;
  double c = 0;
  std::unique_ptr<Node> a, b;
};

std::unique_ptr<Node> random_tree(Draw& d, int depth) {
  auto n = std::make_unique<Node>();
  if (depth == 0 || d.integer(0, 5) == 0) {
    n->op = d.integer(0, 3) ? Node::Var : Node::Const;
    n->var = d.integer(0, N - 1);
    n->c = std::ldexp(double(d.integer(-64, 64)), -5);  // exact in every scalar
    return n;
  }
  n->op = Node::Op(d.integer(Node::Add, Node::kOps - 1));
  n->a = random_tree(d, depth - 1);
  if (n->op <= Node::Div || n->op == Node::Atan2Q) n->b = random_tree(d, depth - 1);
  return n;
}

template <class T>
T eval(const Node& n, const std::array<T, N>& x) {
  using std::atan; using std::atan2; using std::cos; using std::cosh; using std::exp;
  using std::expm1; using std::log; using std::log1p; using std::pow; using std::sin;
  using std::sinh; using std::sqrt; using std::tanh; using std::asinh; using catena::sqr;
  switch (n.op) {
    case Node::Var: return x[n.var];
    case Node::Const: return T(n.c);
    default: break;
  }
  const T a = eval(*n.a, x);
  switch (n.op) {
    case Node::Add: return a + eval(*n.b, x);
    case Node::Sub: return a - eval(*n.b, x);
    case Node::Mul: return a * eval(*n.b, x);
    case Node::Div: return a / (1.5 + sqr(eval(*n.b, x)));
    case Node::Sin: return sin(a);
    case Node::Cos: return cos(a);
    case Node::Atan: return atan(a);
    case Node::Tanh: return tanh(a);
    case Node::Asinh: return asinh(a);
    case Node::Sinh: return sinh(tanh(a));
    case Node::ExpTanh: return exp(tanh(a));
    case Node::SqrtQ: return sqrt(1.0 + sqr(a));
    case Node::LogQ: return log(1.0 + sqr(a));
    case Node::Log1pQ: return log1p(sqr(a));
    case Node::Expm1T: return expm1(tanh(a));
    case Node::CoshT: return cosh(tanh(a));
    case Node::Atan2Q: return atan2(a, 1.5 + sqr(eval(*n.b, x)));
    case Node::Pow3: return pow(tanh(a), 3);
    case Node::Sqr: return sqr(tanh(a));
    case Node::Exp: return exp(atan(a));
    default: return a;
  }
}

template <class S>
std::array<Dual<S, N>, N> variables(const std::array<S, N>& x) {
  std::array<Dual<S, N>, N> d;
  for (int k = 0; k < N; ++k) d[k] = Dual<S, N>::variable(x[k], k);
  return d;
}
template <class S>
std::array<Dual<Dual<S, N>, N>, N> variables2(const std::array<S, N>& x) {
  std::array<Dual<Dual<S, N>, N>, N> d;
  for (int k = 0; k < N; ++k) {
    d[k].a = Dual<S, N>::variable(x[k], k);
    d[k].v[k] = Dual<S, N>(S(1.0));
  }
  return d;
}

double to_double(const MpfrInterval& x) { return catena::selector_value(x); }

TEST(Dual, DerivativesAgreeWithMpfrFiniteDifferences) {
  Draw draw(test_seed() + 1);
  const MpfrInterval::PrecisionScope bits(256);
  const MpfrInterval h(0x1p-70);
  long checked = 0;
  for (int t = 0; t < 300; ++t) {
    const auto tree = random_tree(draw, 4);
    for (int p = 0; p < 5; ++p) {
      std::array<double, N> x;
      for (auto& v : x) v = 4.0 * draw.uniform() - 2.0;
      const auto dd = eval(*tree, variables(x));  // Dual<double>
      std::array<MpfrInterval, N> xm;
      for (int k = 0; k < N; ++k) xm[k] = MpfrInterval(x[k]);
      const auto dm = eval(*tree, variables(xm));  // Dual<MpfrInterval>: exact enclosure
      for (int k = 0; k < N; ++k) {
        auto xp = xm, xq = xm;
        xp[k] = xp[k] + h;
        xq[k] = xq[k] - h;
        const MpfrInterval fd = (eval(*tree, xp) - eval(*tree, xq)) / (2.0 * h);
        const double fdv = to_double(fd), exact = to_double(dm.v[k]);
        // Central differences: error h^2 |f'''| / 6 ~ 1e-42, far below the tolerances.
        EXPECT_NEAR(exact, fdv, 1e-30 * (1.0 + std::fabs(fdv))) << "tree " << t << " d/dx" << k;
        EXPECT_NEAR(dd.v[k], fdv, 1e-9 * (1.0 + std::fabs(fdv))) << "tree " << t << " d/dx" << k;
        ++checked;
      }
    }
  }
  std::cout << "[ cases    ] " << checked << " partial derivatives against finite differences\n";
  ::testing::Test::RecordProperty("derivatives_checked", std::to_string(checked));
}

TEST(Dual, IntervalDualEnclosesPointDerivatives) {
  Draw draw(test_seed() + 2);
  const MpfrInterval::PrecisionScope bits(128);
  long checked = 0;
  for (int t = 0; t < 400; ++t) {
    const auto tree = random_tree(draw, 4);
    std::array<Interval, N> box;
    for (auto& b : box) {
      const double c = 4.0 * draw.uniform() - 2.0, w = std::exp2(-20.0 * draw.uniform());
      b = Interval(c - w, c + w);
    }
    const auto di = eval(*tree, variables(box));
    const auto di2 = eval(*tree, variables2(box));
    for (int p = 0; p < 10; ++p) {
      std::array<double, N> x;
      for (int k = 0; k < N; ++k) x[k] = draw.point(box[k], Profile{});
      std::array<MpfrInterval, N> xm;
      for (int k = 0; k < N; ++k) xm[k] = MpfrInterval(x[k]);
      const auto dm = eval(*tree, variables(xm));
      const auto dd = eval(*tree, variables(x));
      ASSERT_TRUE(catena::subset(catena::to_interval(dm.a), di.a)) << "value, tree " << t;
      EXPECT_TRUE(catena::contains(di.a, dd.a)) << "tree " << t;
      for (int k = 0; k < N; ++k) {
        EXPECT_TRUE(catena::subset(catena::to_interval(dm.v[k]), di.v[k]))
            << "tree " << t << " d/dx" << k << ": " << dm.v[k] << " not in " << di.v[k];
        EXPECT_TRUE(catena::contains(di.v[k], dd.v[k])) << "tree " << t << " d/dx" << k;
        ++checked;
      }
      // Second derivatives: the nested interval dual encloses the exact Hessian at x.
      const auto dm2 = eval(*tree, variables2(xm));
      for (int j = 0; j < N; ++j)
        for (int k = 0; k < N; ++k) {
          EXPECT_TRUE(catena::subset(catena::to_interval(dm2.v[j].v[k]), di2.v[j].v[k]))
              << "tree " << t << " d2/dx" << j << "dx" << k;
          ++checked;
        }
      EXPECT_TRUE(catena::subset(catena::to_interval(dm2.a.a), di2.a.a));
    }
  }
  std::cout << "[ cases    ] " << checked << " first and second derivatives enclosed\n";
  ::testing::Test::RecordProperty("enclosures_checked", std::to_string(checked));
}

TEST(Dual, HessianOfDoubleDualAgreesWithFiniteDifferences) {
  Draw draw(test_seed() + 3);
  const MpfrInterval::PrecisionScope bits(256);
  const MpfrInterval h(0x1p-70);
  for (int t = 0; t < 100; ++t) {
    const auto tree = random_tree(draw, 3);
    std::array<double, N> x;
    for (auto& v : x) v = 4.0 * draw.uniform() - 2.0;
    const auto d2 = eval(*tree, variables2(x));
    std::array<MpfrInterval, N> xm;
    for (int k = 0; k < N; ++k) xm[k] = MpfrInterval(x[k]);
    for (int j = 0; j < N; ++j) {
      auto xp = xm, xq = xm;
      xp[j] = xp[j] + h;
      xq[j] = xq[j] - h;
      const auto gp = eval(*tree, variables(xp)), gq = eval(*tree, variables(xq));
      for (int k = 0; k < N; ++k) {
        const double fd = to_double((gp.v[k] - gq.v[k]) / (2.0 * h));
        EXPECT_NEAR(d2.v[j].v[k], fd, 1e-8 * (1.0 + std::fabs(fd))) << "tree " << t;
        EXPECT_NEAR(d2.v[j].v[k], d2.v[k].v[j], 1e-9 * (1.0 + std::fabs(fd)));
      }
    }
  }
}

TEST(Dual, AbsMinMax) {
  using D = Dual<double, 2>;
  const D x = D::variable(-2.0, 0), y = D::variable(3.0, 1);
  EXPECT_EQ(abs(x).a, 2.0);
  EXPECT_EQ(abs(x).v[0], -1.0);
  EXPECT_EQ(catena::min(x, y).a, -2.0);
  EXPECT_EQ(catena::min(x, y).v[0], 1.0);
  EXPECT_EQ(catena::min(x, y).v[1], 0.0);
  EXPECT_EQ(catena::max(x, y).v[1], 1.0);
  // At a kink, the interval dual's derivative encloses both one-sided slopes.
  using DI = Dual<Interval, 1>;
  const DI z = DI::variable(Interval(-1.0, 1.0), 0);
  EXPECT_TRUE(catena::contains(abs(z).v[0], -1.0) && catena::contains(abs(z).v[0], 1.0));
  EXPECT_TRUE(catena::subset(abs(z).a, Interval(0.0, 1.0)));
  const DI m = catena::max(z, DI(Interval(0.0)));
  EXPECT_TRUE(catena::contains(m.v[0], 0.0) && catena::contains(m.v[0], 1.0));
  // The nested dual reports the second derivative of |x| across 0 as unbounded.
  using DD = Dual<Dual<Interval, 1>, 1>;
  DD w;
  w.a = Dual<Interval, 1>::variable(Interval(-1.0, 1.0), 0);
  w.v[0] = Dual<Interval, 1>(Interval(1.0));
  EXPECT_FALSE(abs(w).v[0].v[0].is_bounded());
}

}  // namespace
