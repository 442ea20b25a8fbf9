#include "catena/robots/request.hpp"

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
  throw std::invalid_argument("no robot file '" + arg + "'");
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

double tension_limit(const Robot& robot, std::optional<double> T) {
  if (!T) return robot.tension_limit;
  if (!std::isfinite(*T) || *T <= 0.0)
    throw std::invalid_argument("--T " + std::to_string(*T) + ": expected a positive finite tension [N]");
  return *T;
}

void check_enumeration(const Robot& robot, const CdprModel& model, const IkEnumerationOptions& opt) {
  if (!std::isfinite(opt.L_max) || opt.L_max <= 0.0)
    throw std::invalid_argument("--lmax " + std::to_string(opt.L_max) + ": expected a positive finite length [m]");
  if (opt.threads < 1) throw std::invalid_argument("--threads " + std::to_string(opt.threads) + ": expected at least 1");
  if (model.n() != 6)
    throw std::invalid_argument("--all: the certified enumeration needs a 6-cable robot, " + robot.name + " has " +
                                std::to_string(model.n()));
}

}  // namespace catena
