// catena selftest: the rounding self-test and a short demonstration of the interval layer.
#include <iostream>

#include "catena/interval/dual.hpp"
#include "catena/interval/interval.hpp"
#include "catena/interval/selftest.hpp"
#include "command.hpp"

namespace {

int run_selftest() {
  const std::string failure = catena::rounding_self_test();
  std::cout << "rounding self-test: " << (failure.empty() ? "passed" : "FAILED: " + failure) << "\n";
  if (!failure.empty()) return 3;
  using catena::Interval;
  volatile double one = 1.0, three = 3.0, ten = 10.0;
  std::cout << "1/3          = " << Interval(one) / Interval(three) << "\n";
  std::cout << "0.1 + 0.2    = " << Interval(one) / Interval(ten) + Interval(0.2) << "\n";
  std::cout << "sqrt([2, 3]) = " << sqrt(Interval(2.0, 3.0)) << "\n";
  std::cout << "asinh([1,2]) = " << asinh(Interval(1.0, 2.0)) << "\n";
  std::cout << "[1,2]/[-1,1] = " << Interval(1.0, 2.0) / Interval(-1.0, 1.0) << "\n";
  // x^2 - x over [0, 1]: the dependency problem, and the derivative over the box from Dual.
  using D = catena::Dual<Interval, 1>;
  const D x = D::variable(Interval(0.0, 1.0), 0);
  const D f = x * x - x;
  std::cout << "x^2 - x on [0,1]: value in " << f.a << ", derivative in " << f.v[0] << "\n";
  return 0;
}

const bool registered = catena::app::register_command(
    {"selftest", "rounding self-test and a short demo of the interval layer",
     [](catena::app::Options&) -> std::function<int()> { return run_selftest; }});

}  // namespace
