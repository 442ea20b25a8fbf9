#include "catena/report/paving.hpp"

#include <stdexcept>

#include "catena/robots/json_input.hpp"
#include "paving_schema.hpp"
#include "schema.hpp"

namespace catena::workspace {

using nlohmann::json;

// The JSON form of each part (nlohmann's to_json/from_json, found by argument-dependent lookup;
// the slice's in schema.hpp, shared with the report). Doubles are written as nlohmann writes them,
// the shortest decimal that reads back to the same double, as in a report.
void to_json(json& j, const InsideCertificate& v);
void from_json(const json& j, InsideCertificate& v);
void to_json(json& j, const OutsideCertificate& v);
void from_json(const json& j, OutsideCertificate& v);
void to_json(json& j, const Cell& v);
void from_json(const json& j, Cell& v);

void to_json(json& j, const InsideCertificate& v) {
  j = json{{"fixed", v.fixed}, {"L0", v.L0},         {"u", v.u},          {"du_dx", v.du_dx},
           {"du_dy", v.du_dy}, {"du_dxx", v.du_dxx}, {"du_dxy", v.du_dxy}, {"du_dyy", v.du_dyy},
           {"radius", v.radius}, {"sheet", v.sheet}};
}
void from_json(const json& j, InsideCertificate& v) {
  v.fixed = j.at("fixed").get<std::vector<int>>();
  v.L0 = j.at("L0").get<std::vector<double>>();
  v.u = j.at("u").get<std::vector<double>>();
  v.du_dx = j.at("du_dx").get<std::vector<double>>();
  v.du_dy = j.at("du_dy").get<std::vector<double>>();
  v.du_dxx = j.at("du_dxx").get<std::vector<double>>();
  v.du_dxy = j.at("du_dxy").get<std::vector<double>>();
  v.du_dyy = j.at("du_dyy").get<std::vector<double>>();
  v.radius = j.at("radius").get<std::vector<double>>();
  v.sheet = j.at("sheet").get<int>();
}

// Only the fields of the reason: an equilibrium cell names no cable, a length cell no direction.
void to_json(json& j, const OutsideCertificate& v) {
  j = json{{"reason", to_string(v.reason)}};
  if (v.reason == OutsideReason::equilibrium) j["y"] = v.y;
  else j["cable"] = v.cable;
}
void from_json(const json& j, OutsideCertificate& v) {
  v = OutsideCertificate{};
  v.reason = get_name<OutsideReason>(j.at("reason"), "outside reason");
  if (v.reason == OutsideReason::equilibrium) v.y = j.at("y").get<std::array<double, 6>>();
  else v.cable = j.at("cable").get<int>();
}

// Only the certificate of the cell's kind.
void to_json(json& j, const Cell& v) {
  j = json{{"box", {v.x0, v.x1, v.y0, v.y1}}, {"kind", to_string(v.kind)}};
  switch (v.kind) {
    case CellKind::inside: j["inside"] = v.inside; break;
    case CellKind::outside: j["outside"] = v.outside; break;
    case CellKind::undecided: j["reason"] = to_string(v.undecided); break;
  }
}
void from_json(const json& j, Cell& v) {
  v = Cell{};
  const auto box = j.at("box").get<std::array<double, 4>>();
  v.x0 = box[0];
  v.x1 = box[1];
  v.y0 = box[2];
  v.y1 = box[3];
  v.kind = get_name<CellKind>(j.at("kind"), "cell kind");
  switch (v.kind) {
    case CellKind::inside: v.inside = j.at("inside").get<InsideCertificate>(); break;
    case CellKind::outside: v.outside = j.at("outside").get<OutsideCertificate>(); break;
    case CellKind::undecided: v.undecided = get_name<UndecidedReason>(j.at("reason"), "undecided reason"); break;
  }
}

// One top-level field a line and one cell a line: compact (a paving holds up to ~10^5 cells), and
// a cell is one line to grep or diff.
std::string to_json_text(const Paving& p) {
  const json head{{"schema", kPavingSchema},
                  {"robot", p.robot},
                  {"cables", p.cables},
                  {"slice", p.slice},
                  {"anchors", p.anchors},
                  {"window", p.window},
                  {"window_source", to_string(p.window_source)},
                  {"min_cell", p.min_cell},
                  {"areas", {{"inside", p.inside_area}, {"outside", p.outside_area}, {"undecided", p.undecided_area}}},
                  {"timings", p.timings},
                  {"counts", p.counts},
                  {"notes", p.notes}};
  std::string out = "{\n";
  const auto field = [&](const char* key) { out += std::string(" \"") + key + "\": " + head.at(key).dump() + ",\n"; };
  for (const char* key : {"schema", "robot", "cables", "slice", "anchors", "window", "window_source", "min_cell", "areas"}) field(key);
  out += " \"cells\": [";
  for (std::size_t k = 0; k < p.cells.size(); ++k) out += (k ? ",\n  " : "\n  ") + json(p.cells[k]).dump();
  out += "\n ],\n";
  field("timings");
  field("counts");
  out += " \"notes\": " + head.at("notes").dump() + "\n}\n";
  return out;
}

Paving paving_from_json_text(const std::string& text) {
  json j;
  try {
    j = io::parse_json(text);
  } catch (const io::InputFileError& e) {
    throw std::runtime_error(e.what());
  }
  check_paving_schema(j);
  Paving p;
  try {
    p.robot = j.at("robot").get<std::string>();
    p.cables = j.at("cables").get<int>();
    p.slice = j.at("slice").get<Slice>();
    p.anchors = j.at("anchors").get<std::vector<std::array<double, 3>>>();
    p.window = j.at("window").get<std::array<double, 4>>();
    p.window_source = get_name<WindowSource>(j.at("window_source"), "window source");
    p.min_cell = j.at("min_cell").get<double>();
    p.inside_area = j.at("areas").at("inside").get<double>();
    p.outside_area = j.at("areas").at("outside").get<double>();
    p.undecided_area = j.at("areas").at("undecided").get<double>();
    p.cells = j.at("cells").get<std::vector<Cell>>();
    p.timings = j.at("timings").get<std::map<std::string, double>>();
    p.counts = j.at("counts").get<std::map<std::string, long>>();
    p.notes = j.at("notes").get<std::vector<std::string>>();
  } catch (const json::exception& e) {
    throw std::runtime_error(std::string("paving does not follow the schema: ") + e.what());
  }
  check_paving_claims(p);
  return p;
}

}  // namespace catena::workspace
