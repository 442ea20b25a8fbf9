// What templated model code includes: every scalar catena evaluates equations with.
#pragma once

#include "catena/interval/interval.hpp"
#include "catena/interval/dual.hpp"

namespace catena {

inline double sqr(double x) { return x * x; }

}  // namespace catena
