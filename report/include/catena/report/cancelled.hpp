// A trace or a verification stopped from outside (TraceOptions::cancelled, VerifyOptions::cancelled):
// it returns no report, no result.
#pragma once

#include <stdexcept>

namespace catena::workspace {

struct Cancelled : std::runtime_error {
  Cancelled() : std::runtime_error("cancelled") {}
};

}  // namespace catena::workspace
