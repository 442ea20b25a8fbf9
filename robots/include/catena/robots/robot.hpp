// A robot as a robot file describes it, converted to SI units (metres, newtons, kilograms).
//
//   struct Robot      name, source file, attachment points A_i (winch outputs) and b_i (platform
//                     frame), per-cable data, platform mass and centre of mass, g, the default
//                     tension limit T, the default slice, and the file's `sources` (where each
//                     number comes from).
//   struct Cable      ideal flag, E [Pa], A0 [m^2], mu [kg/m]; EA0() and w(g) = mu g.
//   struct Slice      z, orientation (roll, pitch, yaw) [rad], start (x, y), L_max, h_min.
//   load_robot(path)  reads and validates a robot file (docs/robot-file.md); throws
//                     catena::RobotFileError with one line naming the file and the field.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace catena {

// A robot file that cannot be used: the message is one line, "<file>: <field>: <problem>".
struct RobotFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Cable {
  bool ideal = false;  // massless and inextensible: E, A0 and mu are unused
  double E = 0.0;      // Young modulus [Pa]
  double A0 = 0.0;     // cross-section at rest [m^2]
  double mu = 0.0;     // linear density [kg/m]
  double EA0() const { return E * A0; }
  double w(double g) const { return mu * g; }  // weight per unit of unstrained length [N/m]
};

// The default horizontal cross-section: platform altitude, orientation and a start pose.
struct Slice {
  double z = 0.0;
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();   // roll, pitch, yaw [rad]; R = Rz Ry Rx
  Eigen::Vector2d start = Eigen::Vector2d::Zero();  // initial pose (x, y) of the tracer
  double L_max = std::numeric_limits<double>::infinity();   // cable length limit (none: inf)
  double h_min = -std::numeric_limits<double>::infinity();  // lowest cable altitude (none: -inf)
};

struct Robot {
  std::string name;
  std::filesystem::path file;            // where it was read from (empty if built in code)
  std::vector<Eigen::Vector3d> A;        // winch output points, world frame [m]
  std::vector<Eigen::Vector3d> b;        // platform attachment points, platform frame [m]
  std::vector<Cable> cables;
  double mass = 0.0;                     // platform mass [kg]
  Eigen::Vector3d com = Eigen::Vector3d::Zero();  // centre of mass offset, platform frame [m]
  double g = 9.81;                       // [m/s^2]
  double tension_limit = 0.0;            // default T [N]
  Slice slice;
  std::map<std::string, std::string> sources;  // where each number comes from (free-form text)

  int n() const { return int(A.size()); }
  double EA0(int i) const { return cables[i].EA0(); }
  double w(int i) const { return cables[i].w(g); }
};

// Reads a robot file; every field is validated (docs/robot-file.md). robot_json.hpp reads one
// from a parsed document.
Robot load_robot(const std::filesystem::path& file);

// R = Rz(yaw) Ry(pitch) Rx(roll): the platform frame's axes in the world frame.
Eigen::Matrix3d rotation_rpy(const Eigen::Vector3d& rpy);

}  // namespace catena
