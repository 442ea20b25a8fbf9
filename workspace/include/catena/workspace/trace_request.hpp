// What a caller asks of a trace (the catena command's options, the Python package's keyword
// arguments), before the robot file's defaults fill what it left unset.
//
//   trace_options(robot, request) -> TraceOptions
//     checks the robot's cable count and every number, and throws std::invalid_argument with one line that names the option
//     as the command spells it ("--T must be positive (got -1.000000)"), so that every front end
//     reports bad input with the same message.
#pragma once

#include <array>
#include <optional>

#include "catena/robots/robot.hpp"
#include "catena/workspace/tracer.hpp"

namespace catena::workspace {

struct TraceRequest {
  std::optional<double> z, T;                 // default: the robot file's slice and T
  std::optional<std::array<double, 2>> start;  // default: the robot file's start pose
  std::optional<double> L_max, h_min;          // default: none
  bool ideal = false;
  bool certified = true;       // false: --float
  bool exact_tension = false;
  double step = 0.25;
  int threads = 1;
  bool singular_curves = true, regions = true;
};

TraceOptions trace_options(const Robot& robot, const TraceRequest& request);

}  // namespace catena::workspace
