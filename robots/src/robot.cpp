// Reading and validating robot files (docs/robot-file.md).
#include "catena/robots/robot.hpp"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <cmath>
#include <set>
#include <sstream>

#include "catena/robots/ideal.hpp"
#include "catena/robots/json_input.hpp"
#include "catena/robots/robot_json.hpp"
#include "catena/robots/robot_checks.hpp"

namespace catena {

Eigen::Matrix3d rotation_rpy(const Eigen::Vector3d& rpy) {
  using Eigen::AngleAxisd;
  using Eigen::Vector3d;
  return (AngleAxisd(rpy.z(), Vector3d::UnitZ()) * AngleAxisd(rpy.y(), Vector3d::UnitY()) *
          AngleAxisd(rpy.x(), Vector3d::UnitX()))
      .toRotationMatrix();
}

namespace {

using nlohmann::json;

constexpr std::size_t kMaxRobotFileBytes = std::size_t(16) << 20;

std::string number_text(double v) {
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

// The accepted range of each physical quantity of a robot file.
struct Range {
  double lo, hi;
  const char* unit;
};
constexpr Range kYoung{1e5, 1e13, "Pa"};           // soft rubber to ten times steel
constexpr Range kDiameter{1e-5, 1.0, "m"};
constexpr Range kSection{1e-10, 1.0, "m^2"};
constexpr Range kDensity{1e-5, 1e3, "kg/m"};        // a thread to a chain
constexpr Range kMass{1e-3, 1e7, "kg"};
constexpr Range kGravity{0.1, 100.0, "m/s^2"};
constexpr Range kTension{1e-3, 1e9, "N"};
constexpr double kMaxCoordinate = 1e4;              // metres, every point and the slice
constexpr int kMaxCables = 64;

// Each check names the file and the field, on one line.
class Reader {
 public:
  explicit Reader(std::filesystem::path file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw RobotFileError(file_.string() + ": " + (field.empty() ? "" : "field '" + io::printable(field) + "': ") +
                         io::printable(what));
  }

  // Rejects fields not in `allowed` and reports a missing required one.
  void fields(const json& obj, const std::string& where, const std::set<std::string>& allowed,
              const std::set<std::string>& required) const {
    if (!obj.is_object()) fail(where, "must be an object");
    for (auto it = obj.begin(); it != obj.end(); ++it)
      if (!allowed.count(it.key())) fail(join(where, it.key()), "unknown field");
    for (const std::string& r : required)
      if (!obj.contains(r)) fail(join(where, r), "missing");
  }

  double number(const json& v, const std::string& field) const {
    if (!v.is_number()) fail(field, "must be a number");
    const double x = v.get<double>();
    if (!std::isfinite(x)) fail(field, "must be a finite number");
    return x;
  }
  double positive(const json& v, const std::string& field) const {
    const double x = number(v, field);
    if (!(x > 0.0)) fail(field, "must be > 0 (got " + number_text(x) + ")");
    return x;
  }
  // A physical quantity within the range where the model and its solvers are meant to work
  // (docs/robot-file.md): far outside it a run would overflow or never end instead of failing.
  double in_range(const json& v, const std::string& field, const Range& r) const {
    const double x = positive(v, field);
    if (!(x >= r.lo && x <= r.hi))
      fail(field, "must lie in [" + number_text(r.lo) + ", " + number_text(r.hi) + "] " + r.unit + " (got " +
                      number_text(x) + ")");
    return x;
  }
  Eigen::VectorXd vec(const json& v, const std::string& field, int size) const {
    if (!v.is_array() || int(v.size()) != size)
      fail(field, "must be an array of " + std::to_string(size) + " numbers");
    Eigen::VectorXd r(size);
    for (int k = 0; k < size; ++k) r(k) = number(v[k], field + "[" + std::to_string(k) + "]");
    return r;
  }
  // A coordinate or length in metres (after the file's unit), at most kMaxCoordinate.
  double length(const json& v, const std::string& field, double unit) const {
    const double x = number(v, field) * unit;
    if (!(std::fabs(x) <= kMaxCoordinate)) fail(field, "is more than " + number_text(kMaxCoordinate) + " m");
    return x;
  }
  // A point or length in metres (after the file's unit), at most kMaxCoordinate from the origin.
  Eigen::VectorXd place(const json& v, const std::string& field, int size, double unit) const {
    const Eigen::VectorXd r = vec(v, field, size) * unit;
    if (!(r.lpNorm<Eigen::Infinity>() <= kMaxCoordinate))
      fail(field, "lies more than " + number_text(kMaxCoordinate) + " m from the origin");
    return r;
  }
  std::string text(const json& v, const std::string& field) const {
    if (!v.is_string()) fail(field, "must be a string");
    return v.get<std::string>();
  }

  static std::string join(const std::string& a, const std::string& b) {
    return a.empty() ? b : a + "." + b;
  }

 private:
  std::filesystem::path file_;
};

Cable read_cable(const Reader& rd, const json& v, const std::string& field) {
  Cable c;
  if (v.is_string()) {
    if (v.get<std::string>() != "ideal") rd.fail(field, "must be \"ideal\" or an object");
    c.ideal = true;
    return c;
  }
  rd.fields(v, field, {"E", "diameter", "A0", "mu"}, {"E", "mu"});
  c.E = rd.in_range(v["E"], field + ".E", kYoung);
  c.mu = rd.in_range(v["mu"], field + ".mu", kDensity);
  const bool has_d = v.contains("diameter"), has_a = v.contains("A0");
  if (has_d == has_a) rd.fail(field, "give exactly one of 'diameter' and 'A0'");
  if (has_a) {
    c.A0 = rd.in_range(v["A0"], field + ".A0", kSection);
  } else {
    const double d = rd.in_range(v["diameter"], field + ".diameter", kDiameter);
    c.A0 = M_PI * d * d / 4.0;
  }
  return c;
}

std::string pose_check(const Robot& r, const Eigen::Vector3d& C, const Eigen::Vector3d& rpy, int& cable);

}  // namespace

Robot robot_from_json(const json& doc, const std::filesystem::path& file) {
  const Reader rd(file);
  rd.fields(doc, "",
            {"name", "description", "units", "A", "b", "cable", "platform", "gravity",
             "tension_limit", "slice", "sources"},
            {"name", "units", "A", "b", "cable", "platform", "tension_limit", "slice", "sources"});
  Robot r;
  r.file = file;
  r.name = rd.text(doc["name"], "name");
  if (doc.contains("description")) rd.text(doc["description"], "description");

  // Lengths of the geometry are in the file's units; cable data are always SI.
  const std::string units = rd.text(doc["units"], "units");
  double unit = 0.0;
  if (units == "m") unit = 1.0;
  else if (units == "cm") unit = 0.01;
  else if (units == "mm") unit = 0.001;
  else rd.fail("units", "unknown units '" + units + "' (use \"m\", \"cm\" or \"mm\")");

  for (const char* key : {"A", "b"})
    if (!doc[key].is_array()) rd.fail(key, "must be an array of [x, y, z] points");
  const int n = int(std::min<std::size_t>(doc["A"].size(), kMaxCables + 1));
  if (n < 6) rd.fail("A", "a suspended CDPR needs at least 6 cables (got " + std::to_string(n) + ")");
  if (n > kMaxCables)
    rd.fail("A", "at most " + std::to_string(kMaxCables) + " cables (got " + std::to_string(doc["A"].size()) + ")");
  if (int(doc["b"].size()) != n)
    rd.fail("b", "has " + std::to_string(doc["b"].size()) + " points, A has " + std::to_string(n));
  for (int i = 0; i < n; ++i) {
    const std::string k = '[' + std::to_string(i) + ']';
    r.A.push_back(rd.place(doc["A"][i], "A" + k, 3, unit));
    r.b.push_back(rd.place(doc["b"][i], "b" + k, 3, unit));
  }

  const json& cable = doc["cable"];
  if (cable.is_array()) {
    if (int(cable.size()) != n)
      rd.fail("cable", "has " + std::to_string(cable.size()) + " entries for " + std::to_string(n) +
                           " cables");
    for (int i = 0; i < n; ++i)
      r.cables.push_back(read_cable(rd, cable[i], "cable[" + std::to_string(i) + "]"));
  } else {
    r.cables.assign(n, read_cable(rd, cable, "cable"));
  }

  const json& pf = doc["platform"];
  rd.fields(pf, "platform", {"mass", "centre_of_mass"}, {"mass"});
  r.mass = rd.in_range(pf["mass"], "platform.mass", kMass);
  if (pf.contains("centre_of_mass"))
    r.com = rd.place(pf["centre_of_mass"], "platform.centre_of_mass", 3, unit);
  if (doc.contains("gravity")) r.g = rd.in_range(doc["gravity"], "gravity", kGravity);
  r.tension_limit = rd.in_range(doc["tension_limit"], "tension_limit", kTension);

  const json& sl = doc["slice"];
  rd.fields(sl, "slice", {"z", "rpy_deg", "start", "L_max", "h_min"}, {"z", "start"});
  r.slice.z = rd.length(sl["z"], "slice.z", unit);
  if (sl.contains("rpy_deg")) {
    r.slice.rpy = rd.vec(sl["rpy_deg"], "slice.rpy_deg", 3);
    if (!(r.slice.rpy.lpNorm<Eigen::Infinity>() <= 360.0)) rd.fail("slice.rpy_deg", "angles must lie in [-360, 360] degrees");
    r.slice.rpy *= M_PI / 180.0;
  }
  r.slice.start = rd.place(sl["start"], "slice.start", 2, unit);
  if (sl.contains("L_max")) {
    rd.positive(sl["L_max"], "slice.L_max");
    r.slice.L_max = rd.length(sl["L_max"], "slice.L_max", unit);
  }
  if (sl.contains("h_min")) r.slice.h_min = rd.length(sl["h_min"], "slice.h_min", unit);

  if (!doc["sources"].is_object()) rd.fail("sources", "must be an object");
  for (const auto& [key, text] : doc["sources"].items()) {
    if (!text.is_string()) rd.fail("sources." + key, "must be a string");
    r.sources[key] = text.get<std::string>();
  }

  // The default pose is one the robot can hold, T one it can work with.
  int which = -1;
  if (const std::string p = pose_check(r, {r.slice.start.x(), r.slice.start.y(), r.slice.z}, r.slice.rpy, which);
      !p.empty())
    rd.fail(which >= 0 ? "A[" + std::to_string(which) + "]" : std::string("slice"), p + " at the default pose");
  if (const std::string p = tension_limit_problem(r, r.tension_limit); !p.empty()) rd.fail("tension_limit", p);
  return r;
}

std::string tension_limit_problem(const Robot& r, double T) {
  if (!std::isfinite(T) || !(T >= kTension.lo && T <= kTension.hi))
    return "a tension limit must lie in [" + number_text(kTension.lo) + ", " + number_text(kTension.hi) + "] N (got " +
           number_text(T) + ")";
  // Equilibrium needs the cables to carry the weight: n T >= m g.
  if (!(r.n() * T >= r.mass * r.g))
    return number_text(T) + " N on each of " + std::to_string(r.n()) + " cables cannot carry the platform's weight " +
           number_text(r.mass * r.g) + " N";
  return "";
}

namespace {

// pose_problem, and the cable it is about (-1: none).
std::string pose_check(const Robot& r, const Eigen::Vector3d& C, const Eigen::Vector3d& rpy, int& cable) {
  cable = -1;
  if (!C.allFinite() || !rpy.allFinite()) return "the pose is not finite";
  if (!(C.lpNorm<Eigen::Infinity>() <= kMaxCoordinate))
    return "the pose lies more than " + number_text(kMaxCoordinate) + " m from the origin";
  const Eigen::Matrix3d R = rotation_rpy(rpy);
  const int n = r.n();
  // A suspended robot: every winch above its attachment point.
  std::vector<Eigen::Vector3d> rb(n);
  for (int i = 0; i < n; ++i) {
    rb[i] = R * r.b[i];
    const Eigen::Vector3d B = C + rb[i];
    if (!(r.A[i].z() > B.z()) && (cable = i) >= 0)
      return "cable " + std::to_string(i + 1) + ": A is not above B (A_z = " + number_text(r.A[i].z()) +
             " m, B_z = " + number_text(B.z()) + " m)";
  }
  // Every cable pulls towards its anchor and gravity is vertical: with every attachment point on one
  // side of every anchor (in x or in y) the horizontal forces cannot balance.
  for (int k = 0; k < 2; ++k) {
    double a_lo = kMaxCoordinate, a_hi = -kMaxCoordinate, b_lo = kMaxCoordinate, b_hi = -kMaxCoordinate;
    for (int i = 0; i < n; ++i) {
      a_lo = std::min(a_lo, r.A[i](k));
      a_hi = std::max(a_hi, r.A[i](k));
      const double b = (C + R * r.b[i])(k);
      b_lo = std::min(b_lo, b);
      b_hi = std::max(b_hi, b);
    }
    if (b_lo > a_hi || b_hi < a_lo)
      return std::string("the platform lies outside the anchors' extent in ") + (k == 0 ? "x" : "y") + " ([" +
             number_text(a_lo) + ", " + number_text(a_hi) + "] m): no equilibrium";
  }
  // The cables' lines constrain all six degrees of freedom (not all through one point, say).
  const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(ideal_wrench_matrix(r.A, rb, C)).singularValues();
  if (!(sv(5) > 1e-9 * sv(0)))
    return "the cables' lines do not constrain the platform's six degrees of freedom (their wrench matrix is "
           "singular: anchors or attachment points coincide or line up)";
  return "";
}

}  // namespace

std::string pose_problem(const Robot& r, const Eigen::Vector3d& C, const Eigen::Vector3d& rpy) {
  int cable;
  return pose_check(r, C, rpy, cable);
}

Robot load_robot(const std::filesystem::path& file) {
  std::string text;
  try {
    text = io::read_input_file(file, kMaxRobotFileBytes);
  } catch (const io::InputFileError& e) {
    throw RobotFileError(e.what());
  }
  json doc;
  try {
    doc = io::parse_json(text);
  } catch (const io::InputFileError& e) {  // syntax, depth, repeated keys, numbers that overflow
    throw RobotFileError(file.string() + ": " + e.what());
  }
  return robot_from_json(doc, file);
}

}  // namespace catena
