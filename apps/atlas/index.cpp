#include "atlas/index.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "atlas/slice.hpp"
#include "catena/report/report.hpp"
#include "catena/robots/json_input.hpp"

namespace catena::app::atlas {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct Row {
  const SliceJob* s = nullptr;
  std::optional<Outcome> outcome;
  std::optional<workspace::Report> report;
  json verify;  // its summary, when there is one
};

long count(const workspace::Report& r, const char* key) {
  const auto it = r.counts.find(key);
  return it == r.counts.end() ? 0 : it->second;
}

Row read_row(const fs::path& dir, const SliceJob& s) {
  Row row{&s, read_outcome(dir, s), std::nullopt, nullptr};
  if (!row.outcome || row.outcome->status != SliceStatus::done) return row;
  const SlicePaths p = slice_paths(dir, s);
  try {
    row.report = workspace::report_from_json_text(io::read_input_file(p.report, std::size_t(1) << 30));
    if (fs::exists(p.verify)) row.verify = io::parse_json(io::read_input_file(p.verify, std::size_t(1) << 30)).at("summary");
  } catch (const std::exception& e) {  // changed since it was recorded
    row.outcome = Outcome{SliceStatus::failed, std::string("its files cannot be read: ") + e.what(), 0.0, 0.0};
    row.report.reset();
  }
  return row;
}

json row_json(const Row& r) {
  const SliceJob& s = *r.s;
  json j{{"slice", s.index},
         {"hash", s.hash},
         {"robot", s.robot},
         {"robot_name", s.robot_name},
         {"cables", workspace::to_string(s.model)},
         {"rpy_deg", s.rpy_deg ? json(*s.rpy_deg) : json(nullptr)},
         {"z", s.z},
         {"T", s.T},
         {"L_max", s.has_L_max ? json(s.L_max) : json(nullptr)},
         {"h", s.has_h ? json(s.h) : json(nullptr)},
         {"trace", s.certified ? "certified" : "float"},
         {"status", workspace::to_string(r.outcome ? r.outcome->status : SliceStatus::failed)},
         {"reason", r.outcome ? r.outcome->reason : "no outcome recorded"},
         {"seconds", {{"trace", r.outcome ? r.outcome->trace_s : 0.0}, {"verify", r.outcome ? r.outcome->verify_s : 0.0}}}};
  if (!r.report) return j;
  const workspace::Report& rep = *r.report;
  json areas = json::array();
  for (const auto& g : rep.regions) areas.push_back(g.area);
  j["certified"] = rep.slice.certified;
  j["union_area"] = rep.union_area;
  j["region_areas"] = areas;
  for (const char* k : {"arcs", "vertices", "certified_vertices", "end_points", "crossings", "regions",
                        "verified_items", "verified_not_certified"})
    j[k] = count(rep, k);
  if (!r.verify.is_null()) j["verify"] = {{"items", r.verify.at("items")}, {"certified", r.verify.at("certified")}};
  const SlicePaths p = slice_paths(fs::path(), s);
  j["files"] = {{"report", p.report.string()}, {"verify", r.verify.is_null() ? json(nullptr) : json(p.verify.string())}};
  return j;
}

std::string csv_field(const json& v) {
  if (v.is_null()) return "";
  if (v.is_array()) {  // an orientation: its numbers apart by spaces, no comma to split on
    std::string s;
    for (const json& e : v) {
      if (!s.empty()) s += ' ';
      s += e.dump();
    }
    return s;
  }
  if (v.is_string()) {
    std::string s = v.get<std::string>(), q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
  }
  return v.dump();
}

// Seconds last: a reader comparing two runs drops that column.
std::string csv(const json& rows) {
  static const char* cols[] = {"slice", "hash", "robot", "cables", "rpy_deg", "z", "T", "L_max", "h", "trace", "status",
                               "certified", "union_area", "regions", "arcs", "vertices", "certified_vertices",
                               "verified_items", "verified_not_certified", "reason"};
  std::string out;
  for (const char* c : cols) out += std::string(c) + ",";
  out += "seconds\n";
  for (const json& r : rows) {
    for (const char* c : cols) out += (r.contains(c) ? csv_field(r[c]) : "") + ",";
    char b[40];
    std::snprintf(b, sizeof b, "%.3f\n", r["seconds"]["trace"].get<double>() + r["seconds"]["verify"].get<double>());
    out += b;
  }
  return out;
}

// The region outlines of a stack's slices at their z, as PLY vertices and edges (closed loops).
std::string ply(const std::string& label, const std::vector<const Row*>& rows) {
  std::ostringstream v, e;
  long nv = 0, ne = 0;
  const auto loop = [&](const std::vector<std::array<double, 2>>& poly, double z) {
    if (poly.size() < 2) return;
    const long first = nv;
    for (const auto& p : poly) {
      char b[96];
      std::snprintf(b, sizeof b, "%.9g %.9g %.9g\n", p[0], p[1], z);
      v << b;
      ++nv;
    }
    for (long k = first; k < nv; ++k) e << k << " " << (k + 1 < nv ? k + 1 : first) << "\n";
    ne += nv - first;
  };
  for (const Row* r : rows)
    for (const auto& g : r->report->regions) {
      loop(g.polygon, r->s->z);
      for (const auto& h : g.holes) loop(h, r->s->z);
    }
  std::ostringstream out;
  out << "ply\nformat ascii 1.0\ncomment catena atlas stack: " << label
      << "\ncomment region outlines of each slice at its z [m]\nelement vertex " << nv
      << "\nproperty float x\nproperty float y\nproperty float z\nelement edge " << ne
      << "\nproperty int vertex1\nproperty int vertex2\nend_header\n"
      << v.str() << e.str();
  return out.str();
}

}  // namespace

Index build_index(const fs::path& dir, const Spec& spec) {
  std::vector<Row> rows;
  for (const SliceJob& s : spec.slices) rows.push_back(read_row(dir, s));
  Index out;
  json jrows = json::array();
  for (const Row& r : rows) {
    jrows.push_back(row_json(r));
    out.all_done = out.all_done && r.report.has_value();
  }
  // Stacks in the order of their first slice; within one, by z.
  std::vector<std::string> order;
  std::map<std::string, std::vector<const Row*>> by_stack;
  for (const Row& r : rows) {
    auto& v = by_stack[r.s->stack];
    if (v.empty()) order.push_back(r.s->stack);
    v.push_back(&r);
  }
  json stacks = json::array();
  for (std::size_t k = 0; k < order.size(); ++k) {
    std::vector<const Row*> v = by_stack[order[k]];
    std::stable_sort(v.begin(), v.end(), [](const Row* a, const Row* b) { return a->s->z < b->s->z; });
    json zs = json::array(), areas = json::array(), ids = json::array(), gaps = json::array();
    double volume = 0.0;
    int intervals = 0;
    for (std::size_t i = 0; i < v.size(); ++i) {
      ids.push_back(v[i]->s->index);
      zs.push_back(v[i]->s->z);
      areas.push_back(v[i]->report ? json(v[i]->report->union_area) : json(nullptr));
      if (i == 0) continue;
      const Row *a = v[i - 1], *b = v[i];
      if (a->report && b->report) {
        volume += 0.5 * (a->report->union_area + b->report->union_area) * (b->s->z - a->s->z);
        ++intervals;
      } else {
        gaps.push_back({a->s->z, b->s->z});
      }
    }
    std::vector<const Row*> done;
    for (const Row* r : v)
      if (r->report) done.push_back(r);
    const std::string name = "stack-" + std::to_string(k) + ".ply";
    stacks.push_back({{"stack", order[k]},
                      {"slices", ids},
                      {"z", zs},
                      {"union_area", areas},
                      {"volume", intervals ? json(volume) : json(nullptr)},
                      {"volume_certified", false},
                      {"volume_gaps", gaps},
                      {"ply", "stacks/" + name}});
    out.ply.emplace_back(name, ply(order[k], done));
  }
  const json index{{"schema", "catena-atlas-index/1"},
                   {"version", version()},
                   {"slices", jrows},
                   {"stacks", stacks},
                   {"notes",
                    {"volume: trapezoid rule over z of each slice's union_area, between neighbouring slices that are "
                     "both done (volume_gaps: the others). Floating point and not certified: the reports carry "
                     "no certified bounds on their areas (the regions are classified in floating point).",
                     "seconds: wall-clock time of the slice's trace and verify; the only field that differs "
                     "between two runs of the same SPEC."}}};
  out.json = index.dump(1) + "\n";
  out.csv = csv(jrows);
  return out;
}

}  // namespace catena::app::atlas
