// What templated model code includes: every scalar catena evaluates equations with.
#pragma once

#include "catena/interval/interval.hpp"
#include "catena/interval/dual.hpp"
#include "catena/interval/reverse.hpp"

// sqr(double) lives in interval.hpp, so that templated code sees it wherever it sees Interval.
