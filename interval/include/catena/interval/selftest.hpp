// The rounding self-test run by the suite and at the start of every catena command.
#pragma once

#include <string>

namespace catena {

// Checks, on values the compiler cannot see, that directed rounding really brackets exact
// results. Returns an empty string on success, else a description of the first failure.
std::string rounding_self_test();

}  // namespace catena
