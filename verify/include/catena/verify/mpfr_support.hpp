// What robots/cable.hpp's piecewise functions need to accept MpfrInterval (value_range and
// hull_of exist there for double, Interval and Dual only). Found by argument-dependent lookup.
#pragma once

#include "catena/interval/mpfr_interval.hpp"

namespace catena {

inline Interval value_range(const MpfrInterval& x) { return to_interval(x); }
inline MpfrInterval hull_of(const MpfrInterval& a, const MpfrInterval& b) { return hull(a, b); }

}  // namespace catena
