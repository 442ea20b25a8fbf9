#include "catena/interval/selftest.hpp"

#include "catena/interval/interval.hpp"

namespace catena {

std::string rounding_self_test() {
  // volatile: the operands must come from memory at run time, not be folded at compile time.
  volatile double one = 1.0, three = 3.0, tiny = 0x1p-60, two = 2.0;
  const Interval third = Interval(one) / Interval(three);
  if (!(third.lo() < third.hi())) return "1/3 rounded down does not differ from 1/3 rounded up";
  if (!(rounding::mul_down(third.lo(), three) < 1.0 && rounding::mul_up(third.hi(), three) >= 1.0))
    return "[1/3] * 3 does not contain 1";
  const Interval s = Interval(one) + Interval(tiny);
  if (!(s.lo() == 1.0 && s.hi() > 1.0)) return "1 + 2^-60 is not enclosed by [1, 1 + ulp]";
  const Interval r = sqrt(Interval(two));
  if (!(r.lo() < r.hi() && rounding::mul_down(r.lo(), r.lo()) <= 2.0 &&
        rounding::mul_up(r.hi(), r.hi()) >= 2.0))
    return "sqrt(2) is not bracketed";
  const Interval e = Interval(one) - Interval(tiny);
  if (!(e.lo() < 1.0 && e.hi() == 1.0)) return "1 - 2^-60 is not enclosed by [1 - ulp, 1]";
  return {};
}

}  // namespace catena
