// What a caller asks of a trace (the catena command's options, the Python package's keyword
// arguments), before the robot file's defaults fill what it left unset.
//
//   trace_options(robot, request) -> TraceOptions
//     checks the robot's cable count (6 or 8), every number, and that the robot can hold the
//     start pose (robots/robot_checks.hpp), and throws std::invalid_argument with one line that
//     names the option as the command spells it, so that every front end reports bad input with
//     the same message.
#pragma once

#include <array>
#include <optional>

#include "catena/robots/robot.hpp"
#include "catena/workspace/tracer.hpp"

namespace catena::workspace {

struct TraceRequest {
  std::optional<double> z, T;                 // default: the robot file's slice and T
  std::optional<std::array<double, 2>> start;  // default: the robot file's start pose
  std::optional<std::array<double, 3>> rpy_deg;  // roll, pitch, yaw [deg]; default: the robot file's slice
  std::optional<double> L_max, h_min;          // default: the robot file's slice.L_max, slice.h_min
  bool no_L_max = false, no_h_min = false;     // no such limit, whatever the robot file says
  bool ideal = false;
  bool certified = true;       // false: --float
  bool exact_tension = false;
  double step = 0.25;
  int threads = 1;
  bool singular_curves = true, regions = true;
};

TraceOptions trace_options(const Robot& robot, const TraceRequest& request);

// The platform's orientation of the slice (rad): request.rpy_deg, converted as the robot file's
// slice.rpy_deg is, or the robot file's. Throws as trace_options for an angle out of range.
Eigen::Vector3d slice_rpy(const Robot& robot, const TraceRequest& request);

}  // namespace catena::workspace
