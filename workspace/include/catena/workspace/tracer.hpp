// The paper's workspace tracer for a suspended robot with 6 cables (section III):
//   extremal poses (III-A): from every IK solution at the start pose, move along x+, x-, y+, y-
//     with Kantorovich-certified steps until a constraint reaches its bound; land on its arc;
//   continuation (III-B): follow each arc with certified steps along its larger tangent
//     component until an end-point (a second constraint at its bound), the closure of the loop or
//     a singularity, then the other way;
//   completion (III-C): every end-point starts the arc of its other leading constraint;
//   crossings (III-D): arcs that cross with different IK solutions, refined and probed along the
//     axes (Fig. 3); singular curves traced on the augmented system IK + J v = 0 (Fig. 4);
//   regions: the faces of the arrangement of all arcs, classified per sheet of IK solutions (Fig. 5);
//   limits (III-E): L0 <= L_max and lowest cable altitude >= h as further kinds of arcs.
#pragma once

#include <Eigen/Core>
#include <array>
#include <functional>
#include <limits>
#include <optional>
#include <string>

#include "catena/report/report.hpp"
#include "catena/robots/model.hpp"
#include "catena/robots/robot.hpp"

namespace catena::workspace {

struct TraceOptions {
  double z = 0.0;
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();
  double T = 0.0;
  double start_x = 0.0, start_y = 0.0;
  double L_max = std::numeric_limits<double>::infinity();   // none
  double h_min = -std::numeric_limits<double>::infinity();  // none
  bool ideal = false;          // trace with ideal (massless, inextensible) cables
  bool certified = true;       // false: --float, fixed step, no Kantorovich
  bool exact_tension = false;  // bound the tension at the upper end A instead of the paper's H_j
  double step = 0.25;          // largest step [m] (--float: the fixed step)
  double step_min = 1e-6;      // a certified step that fails below this is a singularity
  int threads = 1;
  double range = 60.0;         // how far the extremal search goes [m]
  int max_vertices = 4000;     // per arc and direction
  int max_arcs = 200;
  bool crossings = true, singular_curves = true, regions = true;
  std::function<void(const std::string& stage, const std::string& message)> progress;
  // Polled before every continuation step and progress message, outside parallel regions; when
  // it returns true the trace stops by throwing Cancelled (report/cancelled.hpp). A caller that can be
  // interrupted (the Python package) stops a trace this way.
  std::function<bool()> cancelled;
};

// The slice as a report states it, and the robot with the slice's cable model (ideal cables
// when asked): what the tracer and the paving (pave/) both start from.
Slice slice_of(const TraceOptions& opt, const CdprModel& model);
Robot traced_robot(const Robot& robot, const TraceOptions& opt);

// Throws std::invalid_argument (one line) when the start pose is not in the workspace.
Report trace(const Robot& robot, const TraceOptions& opt);

// One floating-point IK solution at a pose (6 cables), by damped Newton from the ideal-cable
// solution (robots/ideal.hpp).
std::optional<std::array<double, 18>> float_ik(const CdprModel& model, double x, double y, double z);

}  // namespace catena::workspace
