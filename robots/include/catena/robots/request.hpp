// What a front end (the catena command, the Python package) asks of a robot and its IK, checked
// the same way for each: every function throws std::invalid_argument with one line naming the
// option as the command spells it.
//
//   resolve_robot(arg, dir)  a robot file path, or the name of a shipped robot: dir/<arg> or
//                            dir/<arg>.json; neither: arg itself, which the reader then refuses
//                            with the system's reason ("cannot open: No such file or directory").
//   parse_pose(text)         "x,y,z" or "x,y,z,roll,pitch,yaw" (metres, degrees), every number
//                            finite: 3 or 6 numbers.
//   check_ik_pose(robot, C, rpy)
//                            a robot of 6 or 8 cables, angles within 360 degrees, a pose the
//                            robot can hold (robot_checks.hpp pose_problem).
//   tension_limit(robot, T)  T when given (robot_checks.hpp tension_limit_problem), else the robot file's.
//   check_enumeration(robot, model, opt)
//                            the certified enumeration's limits: L_max in (0, 1e4] m,
//                            threads 1..256, a 6-cable robot.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "catena/robots/ik_enumeration.hpp"
#include "catena/robots/model.hpp"
#include "catena/robots/robot.hpp"

namespace catena {

std::filesystem::path resolve_robot(const std::string& arg, const std::filesystem::path& dir);
std::vector<double> parse_pose(const std::string& text);
void check_ik_pose(const Robot& robot, const Eigen::Vector3d& C, const Eigen::Vector3d& rpy);
double tension_limit(const Robot& robot, std::optional<double> T);
void check_enumeration(const Robot& robot, const CdprModel& model, const IkEnumerationOptions& opt);

}  // namespace catena
