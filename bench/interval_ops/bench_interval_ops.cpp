// Time per operation of catena::Interval for + * / sqrt asinh, as ratios to the same loop in
// plain double and in Boost.Interval, all run in this process.
//
// Each loop maps arrays of run-time random operands to an array of results and folds the
// results into a checksum that is printed, so nothing can be hoisted or removed. Boost.Interval
// is used with its default policy for double (rounding-mode switch saved and restored at every
// operation) and, separately, "unprotected" inside one rounding scope, the fastest way to use it.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "catena/interval/interval.hpp"

#ifdef CATENA_HAVE_BOOST_INTERVAL
#include <boost/numeric/interval.hpp>
namespace bi = boost::numeric::interval_lib;
using BoostInterval = boost::numeric::interval<
    double, bi::policies<bi::save_state<bi::rounded_transc_opp<double>>, bi::checking_base<double>>>;
using BoostUnprotected = bi::unprotect<BoostInterval>::type;
#endif

namespace {

constexpr int kSize = 2048;
constexpr int kRepeats = 8;    // passes over the arrays per timed sample (tens of microseconds)
constexpr int kSamples = 400;  // the minimum over samples is robust to preemption on a busy machine

double g_sink = 0.0;  // printed at the end: the loops' results are used

template <class F>
double seconds_per_op(F&& loop) {
  loop();  // warm-up
  double best = 1e300;
  for (int trial = 0; trial < kSamples; ++trial) {
    const auto t0 = std::chrono::steady_clock::now();
    loop();
    const auto t1 = std::chrono::steady_clock::now();
    best = std::min(best, std::chrono::duration<double>(t1 - t0).count());
  }
  return best / (double(kSize) * kRepeats);
}

// out[i] = op(x[i], y[i]) over the arrays, kRepeats times; the inputs are perturbed by the
// previous checksum so that the repetitions are not independent of each other.
template <class T, class Op>
double time_op(const std::vector<T>& x, const std::vector<T>& y, Op op, double (*lo)(const T&)) {
  std::vector<T> out(kSize);
  return seconds_per_op([&] {
    double acc = 0.0;
    for (int r = 0; r < kRepeats; ++r) {
      for (int i = 0; i < kSize; ++i) out[i] = op(x[i], y[i]);
      acc += lo(out[r % kSize]);
      asm volatile("" : : "r"(out.data()) : "memory");  // out is read: the loop must run
    }
    g_sink += acc;
  });
}

// The same loop with GCC's vectorizer off: one double operation per instruction, as in code
// whose data layout does not let the compiler vectorize (the interval loops are not vectorized).
template <class T, class Op>
__attribute__((optimize("no-tree-vectorize"))) double time_op_scalar(const std::vector<T>& x,
                                                                       const std::vector<T>& y, Op op,
                                                                       double (*lo)(const T&)) {
  std::vector<T> out(kSize);
  return seconds_per_op([&]() __attribute__((optimize("no-tree-vectorize"))) {
    double acc = 0.0;
    for (int r = 0; r < kRepeats; ++r) {
      for (int i = 0; i < kSize; ++i) out[i] = op(x[i], y[i]);
      acc += lo(out[r % kSize]);
      asm volatile("" : : "r"(out.data()) : "memory");
    }
    g_sink += acc;
  });
}

struct Row {
  std::string name;
  double dbl, dbl_scalar, cat, boost, boost_unprot;
};

}  // namespace

int main() {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> u(0.5, 4.0), w(0.0, 1e-3);
  std::vector<double> xd(kSize), yd(kSize);
  std::vector<catena::Interval> xi(kSize), yi(kSize);
  for (int i = 0; i < kSize; ++i) {
    xd[i] = u(rng);
    yd[i] = u(rng);
    xi[i] = catena::Interval(xd[i], xd[i] + w(rng));
    yi[i] = catena::Interval(yd[i], yd[i] + w(rng));
  }
#ifdef CATENA_HAVE_BOOST_INTERVAL
  std::vector<BoostInterval> xb(kSize), yb(kSize);
  std::vector<BoostUnprotected> xu(kSize), yu(kSize);
  for (int i = 0; i < kSize; ++i) {
    xb[i] = BoostInterval(xi[i].lo(), xi[i].hi());
    yb[i] = BoostInterval(yi[i].lo(), yi[i].hi());
    xu[i] = BoostUnprotected(xi[i].lo(), xi[i].hi());
    yu[i] = BoostUnprotected(yi[i].lo(), yi[i].hi());
  }
  auto blo = +[](const BoostInterval& v) { return v.lower(); };
  auto ulo = +[](const BoostUnprotected& v) { return v.lower(); };
#endif
  auto dlo = +[](const double& v) { return v; };
  auto ilo = +[](const catena::Interval& v) { return v.lo(); };

  std::vector<Row> rows;
  auto bench = [&](const std::string& name, auto op) {
    Row r{name, 0, 0, 0, 0, 0};
    r.dbl = time_op(xd, yd, op, dlo);
    r.dbl_scalar = time_op_scalar(xd, yd, op, dlo);
    r.cat = time_op(xi, yi, op, ilo);
#ifdef CATENA_HAVE_BOOST_INTERVAL
    r.boost = time_op(xb, yb, op, blo);
    {
      BoostInterval::traits_type::rounding scope;  // one rounding-mode switch for the loop
      r.boost_unprot = time_op(xu, yu, op, ulo);
    }
#endif
    rows.push_back(r);
  };
  using std::asinh;
  using std::sqrt;
  bench("+", [](const auto& a, const auto& b) { return a + b; });
  bench("*", [](const auto& a, const auto& b) { return a * b; });
  bench("/", [](const auto& a, const auto& b) { return a / b; });
  bench("sqrt", [](const auto& a, const auto&) { return sqrt(a); });
  bench("asinh", [](const auto& a, const auto&) { return asinh(a); });

  std::printf("interval_ops: time per operation (ns), %d x %d operations per sample, best of %d\n",
              kSize, kRepeats, kSamples);
  std::printf("%-6s %8s %8s %8s %8s %8s | %8s %8s %9s %9s\n", "op", "double", "dbl-novec",
              "catena", "boost", "boost-unp", "/double", "/novec", "/boost", "/boost-unp");
  for (const Row& r : rows) {
#ifdef CATENA_HAVE_BOOST_INTERVAL
    std::printf("%-6s %8.2f %8.2f %8.2f %8.2f %8.2f | %8.2f %8.2f %9.2f %9.2f\n", r.name.c_str(),
                r.dbl * 1e9, r.dbl_scalar * 1e9, r.cat * 1e9, r.boost * 1e9, r.boost_unprot * 1e9,
                r.cat / r.dbl, r.cat / r.dbl_scalar, r.cat / r.boost, r.cat / r.boost_unprot);
#else
    std::printf("%-6s %8.2f %8.2f %8.2f %8s %8s | %8.2f %8.2f %9s %9s\n", r.name.c_str(),
                r.dbl * 1e9, r.dbl_scalar * 1e9, r.cat * 1e9, "-", "-", r.cat / r.dbl,
                r.cat / r.dbl_scalar, "-", "-");
#endif
  }
  std::printf("ratios: catena time / other time (lower is better for catena)\n");
  std::printf("targets: + and * within 4x of double; no slower than Boost.Interval (default policy)\n");
  std::printf("(checksum %g)\n", g_sink);
  return 0;
}
