// catena ik ROBOT --pose x,y,z[,roll,pitch,yaw] [--json]: the floating-point IK at one pose.
//
// The command is a few small functions so that the certified enumeration of every IK
// solution (`--all`, solvers' branch-and-prune) can plug in at ik_solutions().
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "catena/robots/ik.hpp"
#include "catena/robots/model.hpp"
#include "catena/robots/robot.hpp"
#include "command.hpp"

namespace {

using catena::app::InputError;

struct IkRequest {
  std::string robot;
  std::string pose;
  bool json = false;
};

// "x,y,z" or "x,y,z,roll,pitch,yaw" (metres, degrees); every number finite.
std::vector<double> parse_pose(const std::string& text) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    std::size_t used = 0;
    double x = 0.0;
    try {
      x = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    while (used < item.size() && std::isspace(static_cast<unsigned char>(item[used]))) ++used;
    if (item.empty() || used != item.size())
      throw InputError("--pose '" + text + "': '" + item + "' is not a number (expected x,y,z[,roll,pitch,yaw])");
    if (!std::isfinite(x)) throw InputError("--pose '" + text + "': '" + item + "' is not a finite number");
    v.push_back(x);
  }
  if (!text.empty() && text.back() == ',')
    throw InputError("--pose '" + text + "': trailing comma (expected x,y,z[,roll,pitch,yaw])");
  if (v.size() != 3 && v.size() != 6)
    throw InputError("--pose '" + text + "': expected 3 or 6 numbers x,y,z[,roll,pitch,yaw], got " +
                     std::to_string(v.size()));
  return v;
}

// A path, or the name of a shipped robot file (robots/<name>.json).
catena::Robot load(const std::string& name) {
  namespace fs = std::filesystem;
  fs::path p(name);
  const fs::path shipped = fs::path(CATENA_ROBOTS_DIR) / (name + ".json");
  if (!fs::exists(p) && p.extension() != ".json" && fs::exists(shipped)) p = shipped;
  try {
    return catena::load_robot(p);
  } catch (const catena::RobotFileError& e) {
    throw InputError(e.what());
  }
}

// The hook for `--all`: today the floating-point solution from the ideal-cable start.
std::vector<catena::IkSolution> ik_solutions(const catena::CdprModel& model, const Eigen::Vector3d& C) {
  try {
    return {catena::solve_ik(model, C)};
  } catch (const catena::PoseOutsideWorkspace& e) {
    throw InputError(e.what());
  }
}

nlohmann::json to_json(const catena::Robot& robot, const std::vector<double>& pose,
                       const std::vector<catena::IkSolution>& sols) {
  nlohmann::json out;
  out["robot"] = robot.name;
  out["pose"] = pose;
  out["solutions"] = nlohmann::json::array();
  for (const auto& s : sols) {
    nlohmann::json js;
    js["cables"] = nlohmann::json::array();
    for (const auto& c : s.cables)
      js["cables"].push_back({{"Fx", c.Fx}, {"Fz", c.Fz}, {"L0", c.L0}, {"tension_B", c.tension_B},
                              {"tension_A", c.tension_A}, {"lowest_z", c.lowest_z}});
    js["residual"] = s.residual;
    js["residual_cables"] = s.residual_cables;
    js["residual_equilibrium"] = s.residual_equilibrium;
    js["method"] = s.method;
    out["solutions"].push_back(js);
  }
  return out;
}

void print_table(const catena::Robot& robot, const std::vector<double>& pose,
                 const std::vector<catena::IkSolution>& sols) {
  std::printf("%s at (%g, %g, %g) m, roll-pitch-yaw (%g, %g, %g) deg\n", robot.name.c_str(), pose[0],
              pose[1], pose[2], pose[3], pose[4], pose[5]);
  int k = 0;
  for (const auto& s : sols) {
    std::printf("solution %d (%s)\n", ++k, s.method.c_str());
    std::printf("%5s %12s %12s %12s %12s %12s %12s\n", "cable", "Fx [N]", "Fz [N]", "L0 [m]",
                "T_B [N]", "T_A [N]", "lowest z [m]");
    for (std::size_t i = 0; i < s.cables.size(); ++i) {
      const auto& c = s.cables[i];
      std::printf("%5zu %12.4f %12.4f %12.5f %12.4f %12.4f %12.5f\n", i + 1, c.Fx, c.Fz, c.L0,
                  c.tension_B, c.tension_A, c.lowest_z);
    }
    std::printf("residual %.3g (cables %.3g m, equilibrium %.3g of the weight)\n", s.residual,
                s.residual_cables, s.residual_equilibrium);
  }
}

int run_ik(const IkRequest& req) {
  const catena::Robot robot = load(req.robot);
  std::vector<double> pose = parse_pose(req.pose);
  if (pose.size() == 3)
    for (int k = 0; k < 3; ++k) pose.push_back(robot.slice.rpy(k) * 180.0 / M_PI);
  const Eigen::Vector3d rpy = Eigen::Vector3d(pose[3], pose[4], pose[5]) * (M_PI / 180.0);
  const catena::CdprModel model(robot, rpy);
  const Eigen::Vector3d C(pose[0], pose[1], pose[2]);
  const auto sols = ik_solutions(model, C);
  if (req.json)
    std::cout << to_json(robot, pose, sols).dump(2) << "\n";
  else
    print_table(robot, pose, sols);
  return 0;
}

const bool registered = catena::app::register_command(
    {"ik", "inverse kinematics of a robot at one pose (floating point)",
     [](CLI::App& sub) -> std::function<int()> {
       auto req = std::make_shared<IkRequest>();
       sub.add_option("robot", req->robot, "robot file (or the name of a shipped robot)")->required();
       sub.add_option("--pose", req->pose, "x,y,z[,roll,pitch,yaw] in metres and degrees")->required();
       sub.add_flag("--json", req->json, "one JSON object on stdout");
       return [req] { return run_ik(*req); };
     }});

}  // namespace
