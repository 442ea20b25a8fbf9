// The options that name a slice (altitude, tension limit, orientation, limits, cable model), as
// `catena trace` and `catena pave` both take them, and their conversion to a TraceRequest.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>

#include "catena/workspace/trace_request.hpp"
#include "options.hpp"

namespace catena::app {

struct SliceArgs {
  // Not given: the robot file's value (L_max, h: none when the file has none, or with --no-lmax, --no-hmin).
  std::optional<double> z, T, lmax, hmin;
  std::string start, rpy;
  bool ideal = false, exact = false, no_lmax = false, no_hmin = false;
};

void add_slice_options(Options& sub, SliceArgs& a);

// The request of these options; InputError for a malformed --start or --rpy.
workspace::TraceRequest slice_request(const SliceArgs& a);

// K comma-separated numbers (an option's value, e.g. --start x,y); InputError "OPTION must be FORM
// (got 'TEXT')" otherwise.
template <std::size_t K>
std::array<double, K> parse_numbers(const std::string& text, const std::string& option, const std::string& form);

}  // namespace catena::app
