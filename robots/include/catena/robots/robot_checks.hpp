// Whether a robot can work at the values a command is given (the robot file's own values are
// checked the same way by its reader, robot.hpp load_robot). Each returns "" when it can, else
// one line saying why not.
#pragma once

#include <Eigen/Core>
#include <string>

#include "catena/robots/robot.hpp"

namespace catena {

// T outside [1e-3, 1e9] N, or too small to carry the platform (n T < m g).
std::string tension_limit_problem(const Robot& robot, double T);

// The platform cannot be at C with orientation rpy [rad]: not finite or farther than 10 km, a
// winch not above its attachment point, every attachment point on one side of every anchor (no
// horizontal equilibrium), or the cables' lines not constraining six degrees of freedom.
std::string pose_problem(const Robot& robot, const Eigen::Vector3d& C, const Eigen::Vector3d& rpy);

}  // namespace catena
