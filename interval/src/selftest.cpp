#include "catena/interval/selftest.hpp"

#include <cfenv>

#include "catena/interval/interval.hpp"

namespace catena {

namespace {
// Operands must come from memory at run time, not be folded at compile time.
double opaque(double x) {
  volatile double v = x;
  return v;
}
}  // namespace

std::string rounding_self_test() {
  using namespace rounding;
  // The error-free transformations assume round-to-nearest: a library that left another mode
  // set on this thread would break them.
  if (std::fegetround() != FE_TONEAREST) return "the FPU rounding mode is not round-to-nearest";

  const double one = opaque(1.0), three = opaque(3.0), tiny = opaque(0x1p-60), two = opaque(2.0);
  const Interval third = Interval(one) / Interval(three);
  if (!(third.lo() < third.hi() && next_up(third.lo()) == third.hi()))
    return "1/3 is not bracketed by adjacent doubles";
  if (!(mul_down(third.lo(), three) < 1.0 && mul_up(third.hi(), three) >= 1.0))
    return "[1/3] * 3 does not contain 1";
  const Interval s = Interval(one) + Interval(tiny);
  if (!(s.lo() == 1.0 && s.hi() == next_up(1.0))) return "1 + 2^-60 is not enclosed by [1, 1 + ulp]";
  const Interval e = Interval(one) - Interval(tiny);
  if (!(e.lo() == next_down(1.0) && e.hi() == 1.0)) return "1 - 2^-60 is not enclosed by [1 - ulp, 1]";
  if (two_sum_err(one, tiny, one + tiny) != 0x1p-60) return "TwoSum does not recover 2^-60 (reassociation?)";

  // (1 + 2^-30)(1 - 2^-30) = 1 - 2^-60: the fma must see the exact product.
  const double a = opaque(1.0 + 0x1p-30), b = opaque(1.0 - 0x1p-30);
  if (std::fma(a, b, -(a * b)) != -0x1p-60) return "fma does not give the exact product error";
  if (!(mul_down(a, b) == next_down(1.0) && mul_up(a, b) == 1.0))
    return "(1 + 2^-30)(1 - 2^-30) is not enclosed by [1 - ulp, 1]";

  const Interval r = sqrt(Interval(two));
  if (!(next_up(r.lo()) == r.hi() && mul_down(r.lo(), r.lo()) <= 2.0 &&
        mul_up(r.hi(), r.hi()) >= 2.0))
    return "sqrt(2) is not bracketed by adjacent doubles";
  if (!(sqrt(Interval(opaque(4.0))) == Interval(2.0))) return "sqrt(4) is not exactly 2";

  // Overflow, underflow, infinities, 0 * inf.
  const double big = opaque(kMax), dmin = opaque(0x1p-1074);
  const Interval ov = Interval(big) * Interval(two);
  if (!(ov.lo() == kMax && ov.hi() == kInf)) return "max * 2 is not [max, inf]";
  const Interval un = Interval(dmin) * Interval(opaque(0.5));
  if (!(un.lo() == 0.0 && un.hi() == dmin)) return "denorm_min / 2 is not enclosed by [0, denorm_min]";
  const Interval z = Interval(0.0) * Interval::entire();
  if (!(z == Interval(0.0))) return "[0] * entire is not [0] (0 * inf = 0 convention)";
  const Interval q = Interval(one) / Interval(opaque(-1.0), opaque(1.0));
  if (!(q == Interval::entire())) return "1 / [-1, 1] is not entire";
  const Interval h = Interval(one, two) / Interval(0.0, opaque(1.0));
  if (!(h.lo() == 1.0 && h.hi() == kInf)) return "[1, 2] / [0, 1] is not [1, inf]";
  if (!(Interval(one) / Interval(0.0)).is_empty()) return "1 / [0, 0] is not empty";
  const Interval d = Interval(opaque(0x1p-1000)) / Interval(opaque(0x1p60));
  if (!(d.lo() < d.hi() && d.lo() <= 0x1p-1060 && d.hi() >= 0x1p-1060))
    return "2^-1000 / 2^60 (subnormal) is not enclosed";
  return {};
}

}  // namespace catena
