#include "catena/report/report.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "catena/robots/json_input.hpp"
#include "report_schema.hpp"
#include "schema.hpp"

namespace catena::workspace {

Report::Report() = default;
Report::Report(const Report&) = default;
Report::Report(Report&&) noexcept = default;
Report& Report::operator=(const Report&) = default;
Report& Report::operator=(Report&&) noexcept = default;
Report::~Report() = default;

using nlohmann::json;

// The JSON form of each part (nlohmann's to_json/from_json, found by argument-dependent lookup;
// the slice's in schema.hpp, a paving has one too).
void to_json(json& j, const Leading& v);
void from_json(const json& j, Leading& v);
void to_json(json& j, const Vertex& v);
void from_json(const json& j, Vertex& v);
void to_json(json& j, const Arc& v);
void from_json(const json& j, Arc& v);
void to_json(json& j, const EndPoint& v);
void from_json(const json& j, EndPoint& v);
void to_json(json& j, const Probe& v);
void from_json(const json& j, Probe& v);
void to_json(json& j, const Crossing& v);
void from_json(const json& j, Crossing& v);
void to_json(json& j, const SingularPoint& v);
void from_json(const json& j, SingularPoint& v);
void to_json(json& j, const Region& v);
void from_json(const json& j, Region& v);
void to_json(json& j, const Report& v);
void from_json(const json& j, Report& v);

namespace {

constexpr const char* kSchema = "catena-workspace-report/1";

// NaN and infinities have no JSON form: written as null, read back as NaN.
json num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
double get_num(const json& j, const char* key) {
  const json& v = j.at(key);
  if (v.is_null()) return std::nan("");
  if (!v.is_number()) throw std::runtime_error(std::string("field '") + key + "' is not a number");
  return v.get<double>();
}
json nums(const std::vector<double>& v) {
  json a = json::array();
  for (double x : v) a.push_back(num(x));
  return a;
}
std::vector<double> get_nums(const json& j) {
  if (!j.is_array()) throw std::runtime_error("expected an array of numbers");
  std::vector<double> v;
  v.reserve(j.size());
  for (const json& x : j) v.push_back(x.is_null() ? std::nan("") : x.get<double>());
  return v;
}

}  // namespace

std::vector<int> Arc::cables() const {
  std::vector<int> c;
  for (const Leading& l : leading) c.push_back(l.cable);
  return c;
}

void to_json(json& j, const Slice& v) {
  j = json{{"z", v.z},
           {"orientation", v.orientation},
           {"T", v.T},
           {"start", {v.start_x, v.start_y}},
           {"L_max", v.L_max > 0 ? json(v.L_max) : json(nullptr)},
           {"h", v.has_h ? json(v.h) : json(nullptr)},
           {"model", to_string(v.model)},
           {"tension", to_string(v.tension)},
           {"certified", v.certified},
           {"step", v.step}};
}
void from_json(const json& j, Slice& v) {
  v.z = j.at("z").get<double>();
  v.orientation = j.at("orientation").get<std::vector<double>>();
  if (v.orientation.size() != 9) throw std::runtime_error("slice.orientation must have 9 entries");
  v.T = j.at("T").get<double>();
  const auto s = j.at("start").get<std::vector<double>>();
  if (s.size() != 2) throw std::runtime_error("slice.start must be [x, y]");
  v.start_x = s[0];
  v.start_y = s[1];
  v.L_max = j.at("L_max").is_null() ? 0.0 : j.at("L_max").get<double>();
  v.has_h = !j.at("h").is_null();
  v.h = v.has_h ? j.at("h").get<double>() : 0.0;
  v.model = j.contains("model") ? get_name<CableModel>(j.at("model"), "slice.model") : CableModel::sagging;
  v.tension = j.contains("tension") ? get_name<TensionForm>(j.at("tension"), "slice.tension") : TensionForm::B;
  v.certified = j.at("certified").get<bool>();
  v.step = j.value("step", 0.0);
}

void to_json(json& j, const Leading& v) { j = json{{"kind", to_string(v.kind)}, {"cable", v.cable}}; }
void from_json(const json& j, Leading& v) {
  v.kind = get_name<ConstraintKind>(j.at("kind"), "constraint kind");
  v.cable = j.at("cable").get<int>();
}

void to_json(json& j, const Vertex& v) {
  j = json{{"x", v.x}, {"y", v.y}, {"q", nums(v.q)}, {"certified", v.certified},
           {"residual", num(v.residual)}};
  if (v.hausdorff > 0.0) j["hausdorff"] = v.hausdorff;
}
void from_json(const json& j, Vertex& v) {
  v.x = j.at("x").get<double>();
  v.y = j.at("y").get<double>();
  v.q = get_nums(j.at("q"));
  v.certified = j.at("certified").get<bool>();
  v.residual = get_num(j, "residual");
  v.hausdorff = j.contains("hausdorff") ? j.at("hausdorff").get<double>() : 0.0;
}

void to_json(json& j, const Arc& v) {
  j = json{{"id", v.id},
           {"branch", v.branch},
           {"kind", to_string(v.kind)},
           {"leading", v.cables()},
           {"constraints", v.leading},
           {"vertices", v.vertices},
           {"start", v.start},
           {"stop", {to_string(v.stop_forward), to_string(v.stop_backward)}},
           {"closed", v.closed},
           {"end_points", v.end_points}};
  if (v.border != BorderRole::unclassified) j["border"] = to_string(v.border);
}
void from_json(const json& j, Arc& v) {
  v.id = j.at("id").get<int>();
  v.branch = j.at("branch").get<int>();
  const std::string arc = "arc " + std::to_string(v.id) + ": ";
  v.kind = get_name<ConstraintKind>(j.at("kind"), "kind", arc);
  v.leading = j.at("constraints").get<std::vector<Leading>>();
  const auto cables = j.at("leading").get<std::vector<int>>();
  if (cables != v.cables()) throw std::runtime_error("arc " + std::to_string(v.id) + ": 'leading' disagrees with 'constraints'");
  v.vertices = j.at("vertices").get<std::vector<Vertex>>();
  v.start = j.at("start").get<std::string>();
  const json& stop = j.at("stop");
  if (!stop.is_array() || stop.size() != 2) throw std::runtime_error(arc + "'stop' must have 2 entries");
  v.stop_forward = get_name<Stop>(stop[0], "stop", arc);
  v.stop_backward = get_name<Stop>(stop[1], "stop", arc);
  v.closed = j.at("closed").get<bool>();
  v.end_points = j.at("end_points").get<std::vector<int>>();
  v.border = j.contains("border") ? get_name<BorderRole>(j.at("border"), "border role", arc) : BorderRole::unclassified;
}

void to_json(json& j, const EndPoint& v) {
  j = json{{"id", v.id},         {"branch", v.branch},       {"x", v.x},
           {"y", v.y},           {"q", nums(v.q)},           {"leading", v.leading},
           {"arcs", v.arcs},     {"certified", v.certified}, {"used_as_start", v.used_as_start}};
}
void from_json(const json& j, EndPoint& v) {
  v.id = j.at("id").get<int>();
  v.branch = j.at("branch").get<int>();
  v.x = j.at("x").get<double>();
  v.y = j.at("y").get<double>();
  v.q = get_nums(j.at("q"));
  v.leading = j.at("leading").get<std::vector<Leading>>();
  v.arcs = j.at("arcs").get<std::vector<int>>();
  v.certified = j.at("certified").get<bool>();
  v.used_as_start = j.at("used_as_start").get<bool>();
}

void to_json(json& j, const Probe& v) {
  json H = json::array();
  for (const auto& h : v.H) H.push_back(nums(h));
  j = json{{"arc", v.arc}, {"direction", to_string(v.direction)}, {"s", v.s}, {"H_over_T2", H}, {"stop", to_string(v.stop)}};
}
void from_json(const json& j, Probe& v) {
  v.arc = j.at("arc").get<int>();
  v.direction = get_name<Direction>(j.at("direction"), "probe direction");
  v.s = j.at("s").get<std::vector<double>>();
  v.H.clear();
  for (const json& h : j.at("H_over_T2")) v.H.push_back(get_nums(h));
  if (v.H.size() != v.s.size()) throw std::runtime_error("probe: 's' and 'H_over_T2' differ in length");
  v.stop = get_name<ProbeStop>(j.at("stop"), "probe stop");
}

void to_json(json& j, const Crossing& v) {
  json q = json::array();
  for (const auto& x : v.q) q.push_back(nums(x));
  j = json{{"id", v.id},         {"x", v.x},         {"y", v.y},
           {"arcs", v.arcs},     {"branches", v.branches}, {"q", q},
           {"solved", v.solved}, {"certified", v.certified}, {"probes", v.probes}};
}
void from_json(const json& j, Crossing& v) {
  v.id = j.at("id").get<int>();
  v.x = j.at("x").get<double>();
  v.y = j.at("y").get<double>();
  v.arcs = j.at("arcs").get<std::vector<int>>();
  v.branches = j.at("branches").get<std::vector<int>>();
  v.q.clear();
  for (const json& x : j.at("q")) v.q.push_back(get_nums(x));
  v.solved = j.at("solved").get<bool>();
  v.certified = j.at("certified").get<bool>();
  v.probes = j.at("probes").get<std::vector<Probe>>();
}

void to_json(json& j, const SingularPoint& v) {
  j = json{{"id", v.id}, {"branch", v.branch}, {"x", v.x},           {"y", v.y},
           {"q", nums(v.q)}, {"source", v.source}, {"on_curve", v.on_curve}};
}
void from_json(const json& j, SingularPoint& v) {
  v.id = j.at("id").get<int>();
  v.branch = j.at("branch").get<int>();
  v.x = j.at("x").get<double>();
  v.y = j.at("y").get<double>();
  v.q = get_nums(j.at("q"));
  v.source = j.at("source").get<std::string>();
  v.on_curve = j.at("on_curve").get<bool>();
}

void to_json(json& j, const Region& v) {
  j = json{{"id", v.id},       {"branch", v.branch}, {"polygon", v.polygon},
           {"holes", v.holes}, {"area", v.area},     {"arcs", v.arcs}};
}
void from_json(const json& j, Region& v) {
  v.id = j.at("id").get<int>();
  v.branch = j.at("branch").get<int>();
  v.polygon = j.at("polygon").get<std::vector<std::array<double, 2>>>();
  v.holes = j.value("holes", std::vector<std::vector<std::array<double, 2>>>{});
  v.area = j.at("area").get<double>();
  v.arcs = j.value("arcs", std::vector<int>{});
}

void to_json(json& j, const Report& v) {
  j = json{{"schema", kSchema},
           {"robot", v.robot},
           {"cables", v.cables},
           {"slice", v.slice},
           {"anchors", v.anchors},
           {"arcs", v.arcs},
           {"end_points", v.end_points},
           {"crossings", v.crossings},
           {"singular_points", v.singular_points},
           {"regions", v.regions},
           {"union_area", v.union_area},
           {"timings", v.timings},
           {"counts", v.counts},
           {"notes", v.notes}};
}
void from_json(const json& j, Report& v) {
  if (j.value("schema", std::string()) != kSchema)
    throw std::runtime_error(std::string("not a catena workspace report (schema is not ") + kSchema + ")");
  v.robot = j.at("robot").get<std::string>();
  v.cables = j.at("cables").get<int>();
  v.slice = j.at("slice").get<Slice>();
  v.anchors = j.at("anchors").get<std::vector<std::array<double, 3>>>();
  v.arcs = j.at("arcs").get<std::vector<Arc>>();
  v.end_points = j.at("end_points").get<std::vector<EndPoint>>();
  v.crossings = j.at("crossings").get<std::vector<Crossing>>();
  v.singular_points = j.at("singular_points").get<std::vector<SingularPoint>>();
  v.regions = j.at("regions").get<std::vector<Region>>();
  v.union_area = j.at("union_area").get<double>();
  v.timings = j.at("timings").get<std::map<std::string, double>>();
  v.counts = j.at("counts").get<std::map<std::string, long>>();
  v.notes = j.at("notes").get<std::vector<std::string>>();
  for (const Arc& a : v.arcs)
    for (const Vertex& x : a.vertices)
      if (x.q.size() < std::size_t(3 * v.cables))
        throw std::runtime_error("arc " + std::to_string(a.id) + ": a vertex has fewer than 3n unknowns");
}

std::string to_json_text(const Report& r) { return json(r).dump(1) + "\n"; }

Report report_from_json_text(const std::string& text) {
  json j;
  try {
    j = io::parse_json(text);
  } catch (const io::InputFileError& e) {
    throw std::runtime_error(e.what());
  }
  check_report_schema(j);
  try {
    return j.get<Report>();
  } catch (const json::exception& e) {
    throw std::runtime_error(std::string("report does not follow the schema: ") + e.what());
  }
}

std::string polylines_csv(const Report& r) {
  std::ostringstream os;
  os.precision(17);
  os << "arc,branch,kind,leading,index,x,y,certified\n";
  for (const Arc& a : r.arcs) {
    std::string lead;
    for (int c : a.cables()) {
      if (!lead.empty()) lead += '+';
      lead += std::to_string(c);
    }
    for (std::size_t k = 0; k < a.vertices.size(); ++k) {
      const Vertex& v = a.vertices[k];
      os << a.id << ',' << a.branch << ',' << to_string(a.kind) << ',' << lead << ',' << k << ',' << v.x << ','
         << v.y << ',' << (v.certified ? 1 : 0) << '\n';
    }
  }
  return os.str();
}

}  // namespace catena::workspace
