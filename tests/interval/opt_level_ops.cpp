// The same interval operations, compiled into two shared libraries at -O0 and -O3 (see
// CMakeLists.txt): each has its own hidden copy of the interval layer, so the inline hot paths
// and the library functions really are compiled at that level.
#include <vector>

#include "catena/interval/interval.hpp"
#include "catena/interval/reverse.hpp"

#ifndef CATENA_OPS_NAME
#error "CATENA_OPS_NAME must name the entry point"
#endif

namespace {
void put(std::vector<double>& out, const catena::Interval& x) {
  out.push_back(x.lo());
  out.push_back(x.hi());
}
}  // namespace

// in: n intervals as lo, hi pairs. Writes every result's bounds to out (resized).
extern "C" __attribute__((visibility("default"))) void CATENA_OPS_NAME(const double* in, int n,
                                                                      std::vector<double>* out) {
  using namespace catena;
  std::vector<double>& o = *out;
  o.clear();
  // Constants the compiler can see, and fold at -O3.
  put(o, Interval(1.0) / Interval(3.0));
  put(o, Interval(0.1) * Interval(10.0));
  put(o, Interval(1.0) + Interval(0x1p-60));
  put(o, sqrt(Interval(2.0)));
  put(o, Interval(1e308) * Interval(10.0));
  put(o, exp(Interval(1.0)));
  put(o, sin(Interval(3.0)));
  for (int i = 0; i + 1 < n; ++i) {
    const Interval x(in[2 * i], in[2 * i + 1]), y(in[2 * i + 2], in[2 * i + 3]);
    put(o, x + y);
    put(o, x - y);
    put(o, x * y);
    put(o, x / y);
    put(o, sqr(x));
    put(o, sqrt(x));
    put(o, pow(x, 3));
    put(o, pow(x, -2));
    put(o, exp(x));
    put(o, expm1(x));
    put(o, log(x));
    put(o, log1p(x));
    put(o, sinh(x));
    put(o, cosh(x));
    put(o, tanh(x));
    put(o, asinh(x));
    put(o, atan(x));
    put(o, sin(x));
    put(o, cos(x));
    put(o, atan2(y, x));
    put(o, abs(x));
    put(o, hull(x, y));
    put(o, intersect(x, y));
    put(o, inflate(x, 1e-10, 1e-12));
    o.push_back(mid(x));
    o.push_back(rad(x));
    o.push_back(width(x));
    Interval a = x, b = y;
    bwd_mul(Interval(-1.0, 2.0), a, b);
    put(o, a);
    put(o, b);
  }
}
