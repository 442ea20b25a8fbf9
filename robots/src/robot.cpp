// Reading and validating robot files (docs/robot-file.md).
#include "catena/robots/robot.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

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

std::string number_text(double v) {
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

// Each check names the file and the field, on one line.
class Reader {
 public:
  explicit Reader(std::filesystem::path file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw RobotFileError(file_.string() + ": " + (field.empty() ? "" : "field '" + field + "': ") +
                         what);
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
  Eigen::VectorXd vec(const json& v, const std::string& field, int size) const {
    if (!v.is_array() || int(v.size()) != size)
      fail(field, "must be an array of " + std::to_string(size) + " numbers");
    Eigen::VectorXd r(size);
    for (int k = 0; k < size; ++k) r(k) = number(v[k], field + "[" + std::to_string(k) + "]");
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
  c.E = rd.positive(v["E"], field + ".E");
  c.mu = rd.positive(v["mu"], field + ".mu");
  const bool has_d = v.contains("diameter"), has_a = v.contains("A0");
  if (has_d == has_a) rd.fail(field, "give exactly one of 'diameter' and 'A0'");
  if (has_a) {
    c.A0 = rd.positive(v["A0"], field + ".A0");
  } else {
    const double d = rd.positive(v["diameter"], field + ".diameter");
    c.A0 = M_PI * d * d / 4.0;
  }
  return c;
}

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
  const int n = int(doc["A"].size());
  if (n < 6) rd.fail("A", "a suspended CDPR needs at least 6 cables (got " + std::to_string(n) + ")");
  if (int(doc["b"].size()) != n)
    rd.fail("b", "has " + std::to_string(doc["b"].size()) + " points, A has " + std::to_string(n));
  for (int i = 0; i < n; ++i) {
    const std::string k = "[" + std::to_string(i) + "]";
    r.A.push_back(rd.vec(doc["A"][i], "A" + k, 3) * unit);
    r.b.push_back(rd.vec(doc["b"][i], "b" + k, 3) * unit);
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
  r.mass = rd.positive(pf["mass"], "platform.mass");
  if (pf.contains("centre_of_mass"))
    r.com = rd.vec(pf["centre_of_mass"], "platform.centre_of_mass", 3) * unit;
  if (doc.contains("gravity")) r.g = rd.positive(doc["gravity"], "gravity");
  r.tension_limit = rd.positive(doc["tension_limit"], "tension_limit");

  const json& sl = doc["slice"];
  rd.fields(sl, "slice", {"z", "rpy_deg", "start", "L_max", "h_min"}, {"z", "start"});
  r.slice.z = rd.number(sl["z"], "slice.z") * unit;
  if (sl.contains("rpy_deg")) r.slice.rpy = rd.vec(sl["rpy_deg"], "slice.rpy_deg", 3) * (M_PI / 180.0);
  r.slice.start = rd.vec(sl["start"], "slice.start", 2) * unit;
  if (sl.contains("L_max")) r.slice.L_max = rd.positive(sl["L_max"], "slice.L_max") * unit;
  if (sl.contains("h_min")) r.slice.h_min = rd.number(sl["h_min"], "slice.h_min") * unit;

  if (!doc["sources"].is_object()) rd.fail("sources", "must be an object");
  r.sources = doc["sources"];

  // A suspended robot: every winch above its attachment point at the default pose.
  const Eigen::Matrix3d R = rotation_rpy(r.slice.rpy);
  const Eigen::Vector3d C(r.slice.start.x(), r.slice.start.y(), r.slice.z);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d B = C + R * r.b[i];
    if (!(r.A[i].z() > B.z()))
      rd.fail("A[" + std::to_string(i) + "]",
              "cable " + std::to_string(i + 1) + ": A is not above B at the default pose (A_z = " +
                  number_text(r.A[i].z()) + " m, B_z = " + number_text(B.z()) + " m)");
  }
  return r;
}

Robot load_robot(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw RobotFileError(file.string() + ": cannot open the robot file");
  json doc;
  try {
    doc = json::parse(in);
  } catch (const json::exception& e) {  // syntax errors, and numbers that overflow (1e999)
    std::string what = e.what();
    for (char& ch : what)
      if (ch == '\n') ch = ' ';
    throw RobotFileError(file.string() + ": not valid JSON: " + what);
  }
  return robot_from_json(doc, file);
}

}  // namespace catena
