#include "atlas/spec.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <set>

#include "catena/robots/json_input.hpp"
#include "catena/robots/robot_checks.hpp"
#include "catena/workspace/trace_request.hpp"
#include "command.hpp"
#include "common.hpp"

namespace catena::app::atlas {

namespace {

using nlohmann::json;
using Value = std::optional<double>;  // nothing: no such limit (L_max, h given as null)

constexpr std::size_t kMaxSlices = 100000;

[[noreturn]] void bad(const std::string& what) { throw InputError("SPEC: " + what); }

double number(const json& j, const std::string& key) {
  if (!j.is_number()) bad(key + " must be a number (got " + io::printable(j.dump()) + ")");
  const double v = j.get<double>();
  if (!std::isfinite(v)) bad(key + " must be a finite number");
  return v;
}

// A grid dimension: a number, a list, or a range {from, to, step} / {from, to, count}.
std::vector<Value> grid(const json& j, const std::string& key, bool nullable) {
  std::vector<Value> out;
  const auto one = [&](const json& v) {
    if (nullable && v.is_null()) return Value{};
    return Value{number(v, key)};
  };
  if (j.is_array()) {
    if (j.empty()) bad(key + " is an empty list");
    if (j.size() > kMaxSlices) bad(key + " has more than " + std::to_string(kMaxSlices) + " values");
    for (const json& v : j) out.push_back(one(v));
    return out;
  }
  if (!j.is_object()) return {one(j)};
  for (const auto& [k, v] : j.items())
    if (k != "from" && k != "to" && k != "step" && k != "count")
      bad(key + ": unknown field '" + io::printable(k) + "' (a range is {from, to, step} or {from, to, count})");
  if (!j.contains("from") || !j.contains("to") || j.contains("step") == j.contains("count"))
    bad(key + ": a range is {from, to, step} or {from, to, count}");
  const double from = number(j["from"], key + ".from"), to = number(j["to"], key + ".to");
  if (from > to) bad(key + ": from " + j["from"].dump() + " is above to " + j["to"].dump());
  double n = 0.0, step = 0.0;
  if (j.contains("step")) {
    step = number(j["step"], key + ".step");
    if (!(step > 0.0)) bad(key + ".step must be positive");
    n = std::floor((to - from) / step + 1e-9) + 1.0;  // `to` itself when the steps reach it up to rounding
  } else {
    n = number(j["count"], key + ".count");
    if (n != std::floor(n) || n < 1.0) bad(key + ".count must be a positive integer");
    if (n == 1.0 && from != to) bad(key + ": count 1 needs from = to");
    step = n > 1.0 ? (to - from) / (n - 1.0) : 0.0;
  }
  if (n > double(kMaxSlices)) bad(key + " has more than " + std::to_string(kMaxSlices) + " values");
  for (int k = 0; k < int(n); ++k) out.push_back(k + 1 == int(n) && j.contains("count") ? to : from + k * step);
  return out;
}

std::vector<std::string> strings(const json& j, const std::string& key) {
  std::vector<std::string> out;
  const json list = j.is_array() ? j : json::array({j});
  if (list.empty()) bad(key + " is an empty list");
  for (const json& v : list) {
    if (!v.is_string() || v.get<std::string>().empty()) bad(key + " must be a name or a list of names");
    out.push_back(v.get<std::string>());
  }
  return out;
}

std::string g17(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

// FNV-1a, 64 bits: enough to tell a million slices apart, and the same on every machine.
std::string fnv1a(const std::string& s) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  char b[17];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h));
  return b;
}

struct LoadedRobot {
  std::string arg, contents;
  Robot robot;
};

LoadedRobot load(const std::string& arg) {
  LoadedRobot r{arg, {}, {}};
  const std::filesystem::path p = resolve_robot(arg);
  try {
    r.contents = io::read_input_file(p, std::size_t(1) << 24);
    r.robot = load_robot(p);
  } catch (const std::exception& e) {
    bad("robot '" + io::printable(arg) + "': " + e.what());
  }
  return r;
}

// Checks a slice as `catena trace` would (workspace::trace_options); a start pose the robot cannot
// hold at this z is the slice's failure, not the SPEC's.
void check(const Robot& r, const SliceJob& s) {
  workspace::TraceRequest q;
  q.z = s.z;
  q.T = s.T;
  q.start = {s.start_x, s.start_y};
  q.rpy_deg = s.rpy_deg;
  if (s.has_L_max) q.L_max = s.L_max; else q.no_L_max = true;
  if (s.has_h) q.h_min = s.h; else q.no_h_min = true;
  q.ideal = s.model == workspace::CableModel::ideal;
  q.certified = s.certified;
  q.step = s.step;
  try {
    workspace::trace_options(r, q);
  } catch (const std::invalid_argument& e) {
    if (pose_problem(r, {s.start_x, s.start_y, s.z}, workspace::slice_rpy(r, q)).empty())
      bad("slice " + std::to_string(s.index) + " (" + s.stack + ", z " + shown(s.z) + "): " + e.what());
  }
}

}  // namespace

std::string shown(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

std::vector<std::string> trace_args(const SliceJob& s) {
  std::vector<std::string> a{"trace", s.robot_file.string(), "--z", g17(s.z), "--T", g17(s.T), "--start",
                             g17(s.start_x) + "," + g17(s.start_y), "--step", g17(s.step), "--threads", "1"};
  if (s.has_L_max) a.insert(a.end(), {"--lmax", g17(s.L_max)}); else a.push_back("--no-lmax");
  if (s.has_h) a.insert(a.end(), {"--hmin", g17(s.h)}); else a.push_back("--no-hmin");
  if (s.model == workspace::CableModel::ideal) a.push_back("--ideal");
  if (!s.certified) a.push_back("--float");
  if (s.rpy_deg) a.insert(a.end(), {"--rpy", g17((*s.rpy_deg)[0]) + "," + g17((*s.rpy_deg)[1]) + "," + g17((*s.rpy_deg)[2])});
  return a;
}

Spec read_spec(const std::filesystem::path& path) {
  json d;
  try {
    d = io::parse_json(io::read_input_file(path, std::size_t(1) << 24));
  } catch (const io::InputFileError& e) {
    throw InputError(std::string("SPEC ") + e.what());
  }
  if (!d.is_object()) bad("not a JSON object");
  static const std::set<std::string> known{"description", "robots", "z", "T", "L_max", "h", "cables",
                                           "rpy_deg", "start", "certified", "step", "timeout", "verify"};
  for (const auto& [k, v] : d.items())
    if (!known.count(k)) bad("unknown field '" + io::printable(k) + "'");
  if (!d.contains("robots")) bad("no robots");
  Spec spec;
  if (d.contains("timeout")) {
    spec.timeout = number(d["timeout"], "timeout");
    if (!(spec.timeout > 0.0 && spec.timeout <= 1e6)) bad("timeout must lie in (0, 1e6] s");
  }
  const auto flag = [&](const char* key, bool fallback) {
    if (!d.contains(key)) return fallback;
    if (!d[key].is_boolean()) bad(std::string(key) + " must be true or false");
    return d[key].get<bool>();
  };
  spec.verify = flag("verify", true);
  const bool certified = flag("certified", true);
  const double step = d.contains("step") ? number(d["step"], "step") : 0.25;
  std::optional<std::array<double, 2>> start;
  if (d.contains("start")) {
    if (!d["start"].is_array() || d["start"].size() != 2) bad("start must be [x, y]");
    start = {number(d["start"][0], "start"), number(d["start"][1], "start")};
  }
  std::vector<workspace::CableModel> models;
  for (const std::string& m : d.contains("cables") ? strings(d["cables"], "cables") : std::vector<std::string>{"sagging"}) {
    const auto v = workspace::parse_name<workspace::CableModel>(m);
    if (!v) bad("cables: '" + io::printable(m) + "' is not one of " + workspace::word_list<workspace::CableModel>());
    models.push_back(*v);
  }
  // Orientations: one [roll, pitch, yaw] or a list of them; none given: each robot file's.
  std::vector<std::optional<std::array<double, 3>>> orientations{std::nullopt};
  if (d.contains("rpy_deg")) {
    const json& o = d["rpy_deg"];
    const json list = o.is_array() && !o.empty() && o[0].is_array() ? o : json::array({o});
    orientations.clear();
    for (const json& v : list) {
      if (!v.is_array() || v.size() != 3) bad("rpy_deg must be [roll, pitch, yaw] or a list of them (degrees)");
      std::array<double, 3> a;
      for (int k = 0; k < 3; ++k) {
        a[k] = number(v[k], "rpy_deg");
        if (!(std::fabs(a[k]) <= 360.0)) bad("rpy_deg: angles must lie in [-360, 360] degrees");
      }
      orientations.push_back(a);
    }
    if (orientations.size() > kMaxSlices) bad("rpy_deg has more than " + std::to_string(kMaxSlices) + " values");
  }
  std::vector<LoadedRobot> robots;
  for (const std::string& a : strings(d["robots"], "robots")) robots.push_back(load(a));
  const auto dim = [&](const char* key, bool nullable, Value fallback) {
    return d.contains(key) ? grid(d[key], key, nullable) : std::vector<Value>{fallback};
  };
  std::map<std::string, int> seen;  // hash -> slice
  for (const LoadedRobot& lr : robots) {
    const Robot& r = lr.robot;
    const auto none_if_inf = [](double v) { return std::isfinite(v) ? Value{v} : Value{}; };
    const auto zs = dim("z", false, r.slice.z), Ts = dim("T", false, r.tension_limit);
    const auto Ls = dim("L_max", true, none_if_inf(r.slice.L_max)), hs = dim("h", true, none_if_inf(r.slice.h_min));
    if (double(robots.size()) * models.size() * orientations.size() * Ls.size() * hs.size() * Ts.size() * zs.size() >
        kMaxSlices)
      bad("more than " + std::to_string(kMaxSlices) + " slices");
    for (const auto model : models)
      for (const auto& rpy : orientations)
        for (const Value& L : Ls)
          for (const Value& h : hs)
            for (const Value& T : Ts)
              for (const Value& z : zs) {
                SliceJob s;
                s.index = int(spec.slices.size());
                s.robot = lr.arg;
                s.robot_name = r.name;
                s.robot_file = r.file;
                s.z = *z;
                s.T = *T;
                s.start_x = start ? (*start)[0] : r.slice.start.x();
                s.start_y = start ? (*start)[1] : r.slice.start.y();
                s.step = step;
                s.has_L_max = bool(L);
                s.L_max = L.value_or(0.0);
                s.has_h = bool(h);
                s.h = h.value_or(0.0);
                s.model = model;
                s.certified = certified;
                s.rpy_deg = rpy;
                s.stack = lr.arg + " " + workspace::to_string(model) +
                          (rpy ? " rpy " + shown((*rpy)[0]) + "," + shown((*rpy)[1]) + "," + shown((*rpy)[2]) : "") +
                          " T " + shown(s.T) + " L_max " + (L ? shown(*L) : "none") + " h " + (h ? shown(*h) : "none") +
                          (certified ? "" : " float");
                check(r, s);
                std::string key = std::string("catena-atlas-slice/1\n") + version() + "\n" + lr.contents + "\n";
                for (const std::string& a : trace_args(s)) key += (a == s.robot_file.string() ? "ROBOT" : a) + "\n";
                key += spec.verify && certified ? "verify\n" : "";
                s.hash = fnv1a(key);
                if (const auto [it, fresh] = seen.emplace(s.hash, s.index); !fresh)
                  bad("slices " + std::to_string(it->second) + " and " + std::to_string(s.index) + " are the same slice");
                spec.slices.push_back(std::move(s));
              }
  }
  return spec;
}

}  // namespace catena::app::atlas
