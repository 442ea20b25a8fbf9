#include "catena/robots/request.hpp"

#include "catena/robots/robot_checks.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace catena {

std::filesystem::path resolve_robot(const std::string& arg, const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  const fs::path p(arg);
  if (fs::exists(p)) return p;
  if (!dir.empty())
    for (const std::string& name : {arg, arg + ".json"}) {
      const fs::path q = dir / name;
      if (fs::exists(q)) return q;
    }
  return p;
}

std::vector<double> parse_pose(const std::string& text) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    // strtod: "nan", "inf" and overflowing literals (1e999 -> inf) parse, and are refused below.
    char* end = nullptr;
    const double x = std::strtod(item.c_str(), &end);
    std::size_t used = std::size_t(end - item.c_str());
    while (used < item.size() && std::isspace(static_cast<unsigned char>(item[used]))) ++used;
    if (item.empty() || used != item.size())
      throw std::invalid_argument("--pose '" + text + "': '" + item + "' is not a number (expected x,y,z[,roll,pitch,yaw])");
    if (!std::isfinite(x)) throw std::invalid_argument("--pose '" + text + "': '" + item + "' is not a finite number");
    v.push_back(x);
  }
  if (!text.empty() && text.back() == ',')
    throw std::invalid_argument("--pose '" + text + "': trailing comma (expected x,y,z[,roll,pitch,yaw])");
  if (v.size() != 3 && v.size() != 6)
    throw std::invalid_argument("--pose '" + text + "': expected 3 or 6 numbers x,y,z[,roll,pitch,yaw], got " +
                                std::to_string(v.size()));
  return v;
}

void check_ik_pose(const Robot& robot, const Eigen::Vector3d& C, const Eigen::Vector3d& rpy) {
  if (robot.n() != 6 && robot.n() != 8)
    throw std::invalid_argument(robot.name + ": ik handles robots of 6 or 8 cables, this one has " +
                                std::to_string(robot.n()));
  if (!(rpy.lpNorm<Eigen::Infinity>() <= 2.0 * M_PI))
    throw std::invalid_argument("--pose: angles must lie in [-360, 360] degrees");
  if (const std::string p = pose_problem(robot, C, rpy); !p.empty()) throw std::invalid_argument("--pose: " + p);
}

double tension_limit(const Robot& robot, std::optional<double> T) {
  if (!T) return robot.tension_limit;
  if (const std::string p = tension_limit_problem(robot, *T); !p.empty()) throw std::invalid_argument("--T: " + p);
  return *T;
}

void check_enumeration(const Robot& robot, const CdprModel& model, const IkEnumerationOptions& opt) {
  if (!(opt.L_max > 0.0 && opt.L_max <= 1e4))
    throw std::invalid_argument("--lmax " + std::to_string(opt.L_max) + ": expected a length in (0, 1e4] m");
  if (opt.threads < 1 || opt.threads > 256)
    throw std::invalid_argument("--threads " + std::to_string(opt.threads) + ": expected 1..256");
  if (model.n() != 6)
    throw std::invalid_argument("--all: the certified enumeration needs a 6-cable robot, " + robot.name + " has " +
                                std::to_string(model.n()));
}

}  // namespace catena
