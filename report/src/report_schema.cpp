// The strict schema of a workspace report (docs/report.md), checked on the JSON document before it
// is read: every field known and present, every array of its exact length, every number finite
// and within sane bounds, every id unique. A report that fails is refused with one line naming
// the field, e.g. "field 'arcs[3].vertices[7].q': 19 numbers, expected 18 (3n)". What the ids
// refer to is verify's to check (verify/src/whole_topology.cpp): a report may be a part of one.
#include <set>
#include <string>

#include "catena/report/report.hpp"
#include "report_schema.hpp"
#include "schema.hpp"

namespace catena::workspace {

using nlohmann::json;

void check_slice(const Schema& s, const json& sl, const std::string& f) {
  s.fields(sl, f, {"z", "orientation", "T", "start", "L_max", "h", "model", "tension", "certified", "step"});
  s.number(sl["z"], f + ".z", -kMaxCoordinate, kMaxCoordinate);
  s.numbers(sl["orientation"], f + ".orientation", 9, -1.0 - 1e-9, 1.0 + 1e-9);
  s.number(sl["T"], f + ".T", 1e-3, 1e9);
  s.numbers(sl["start"], f + ".start", 2, -kMaxCoordinate, kMaxCoordinate);
  s.number_or_null(sl["L_max"], f + ".L_max", 1e-9, kMaxCoordinate);  // null: no limit
  s.number_or_null(sl["h"], f + ".h", -kMaxCoordinate, kMaxCoordinate);
  s.name<CableModel>(sl["model"], f + ".model");
  s.name<TensionForm>(sl["tension"], f + ".tension");
  s.boolean(sl["certified"], f + ".certified");
  s.number(sl["step"], f + ".step", 0.0, 10.0);
}

void check_anchors(const Schema& s, const json& a, int n) {
  s.array(a, "anchors");
  if (a.size() != std::size_t(n)) s.fail("anchors", std::to_string(a.size()) + " points for " + std::to_string(n) + " cables");
  for (std::size_t i = 0; i < a.size(); ++i) s.numbers(a[i], Schema::item("anchors", i), 3, -kMaxCoordinate, kMaxCoordinate);
}

void check_timings_counts_notes(const Schema& s, const json& j) {
  const json& timings = j["timings"];
  if (!timings.is_object()) s.fail("timings", "must be an object");
  for (auto it = timings.begin(); it != timings.end(); ++it) s.number(*it, "timings." + it.key(), 0.0, 1e9);
  const json& counts = j["counts"];
  if (!counts.is_object()) s.fail("counts", "must be an object");
  for (auto it = counts.begin(); it != counts.end(); ++it) s.integer(*it, "counts." + it.key(), 0, 1L << 50);
  const json& notes = s.array(j["notes"], "notes");
  for (std::size_t k = 0; k < notes.size(); ++k) s.text(notes[k], Schema::item("notes", k));
}

void check_report_schema(const json& j) {
  const Schema s;
  s.fields(j, "", {"schema", "robot", "cables", "slice", "anchors", "arcs", "end_points", "crossings", "singular_points",
                   "regions", "union_area", "timings", "counts", "notes"});
  s.text(j["robot"], "robot");
  const int n = int(s.integer(j["cables"], "cables", 6, 64));
  const std::size_t q3 = std::size_t(3 * n);

  check_slice(s, j["slice"], "slice");

  check_anchors(s, j["anchors"], n);

  // Ids first: references are checked against them.
  const auto ids = [&](const char* key) {
    std::set<long> out;
    const json& a = s.array(j[key], key);
    for (std::size_t k = 0; k < a.size(); ++k) {
      const std::string f = Schema::item(key, k);
      if (!a[k].is_object() || !a[k].contains("id")) s.fail(f, "must be an object with an 'id'");
      if (!out.insert(s.integer(a[k]["id"], f + ".id", 0, 1L << 30)).second) s.fail(f + ".id", "repeats an earlier id");
    }
    return out;
  };
  ids("arcs");
  ids("end_points");
  ids("crossings");
  ids("singular_points");
  ids("regions");
  const auto refs = [&](const json& v, const std::string& field, std::size_t most) {
    s.array(v, field);
    if (v.size() > most) s.fail(field, std::to_string(v.size()) + " ids, at most " + std::to_string(most));
    for (std::size_t k = 0; k < v.size(); ++k) s.integer(v[k], Schema::item(field, k), 0, 1L << 30);
  };
  // A constraint {"kind", "cable"}: cable 1..n, 0 for "singular".
  const auto constraint = [&](const json& c, const std::string& f) {
    s.fields(c, f, {"kind", "cable"});
    const ConstraintKind kind = s.name<ConstraintKind>(c["kind"], f + ".kind");
    if (kind == ConstraintKind::singular) s.integer(c["cable"], f + ".cable", 0, 0);
    else s.integer(c["cable"], f + ".cable", 1, n);
    return kind;
  };
  const auto q_values = [&](const json& v, const std::string& f, std::size_t size, const std::string& what) {
    s.array(v, f);
    if (v.size() != size) s.fail(f, std::to_string(v.size()) + " numbers, expected " + std::to_string(size) + " (" + what + ")");
    s.numbers(v, f, size, -kMaxUnknown, kMaxUnknown);
  };
  const json& arcs = j["arcs"];
  for (std::size_t a = 0; a < arcs.size(); ++a) {
    const std::string f = Schema::item("arcs", a);
    const json& arc = arcs[a];
    s.fields(arc, f, {"id", "branch", "kind", "leading", "constraints", "vertices", "start", "stop", "closed", "end_points"},
             {"border"});
    s.integer(arc["branch"], f + ".branch", 0, 1 << 20);
    const ConstraintKind kind = s.name<ConstraintKind>(arc["kind"], f + ".kind");
    const json& cons = s.array(arc["constraints"], f + ".constraints");
    const bool singular = kind == ConstraintKind::singular;
    const std::size_t lead = cons.size();
    if (singular ? lead != 1 : n == 6 ? lead != 1 : (lead < 1 || lead > std::size_t(n - 5)))
      s.fail(f + ".constraints", std::to_string(lead) + " constraints, expected " +
                                     (singular || n == 6 ? std::string("1") : "1 to " + std::to_string(n - 5)));
    for (std::size_t c = 0; c < lead; ++c) constraint(cons[c], Schema::item(f + ".constraints", c));
    if (cons[0]["kind"] != arc["kind"]) s.fail(f + ".kind", "is not the kind of its first constraint");
    s.array(arc["leading"], f + ".leading");
    if (arc["leading"].size() != lead) s.fail(f + ".leading", "does not list the cables of its constraints");
    for (std::size_t c = 0; c < lead; ++c)
      if (arc["leading"][c] != cons[c]["cable"]) s.fail(Schema::item(f + ".leading", c), "is not the cable of constraint " + std::to_string(c));
    // A vertex's q: the IK unknowns (3n); on a singular curve with the kernel vector (6n); on a
    // stationary piece of k < n - 5 constraints with the multipliers mu (2n + 6) and lambda (k - 1).
    const bool stationary = !singular && n > 6 && lead < std::size_t(n - 5);
    const std::size_t qn = singular ? 2 * q3 : stationary ? q3 + std::size_t(2 * n + 6) + lead - 1 : q3;
    const std::string qwhat = singular ? "3n and the kernel vector" : stationary ? "3n, mu and lambda" : "3n";
    const json& vs = s.array(arc["vertices"], f + ".vertices");
    for (std::size_t k = 0; k < vs.size(); ++k) {
      const std::string g = Schema::item(f + ".vertices", k);
      s.fields(vs[k], g, {"x", "y", "q", "certified", "residual"}, {"hausdorff"});
      if (vs[k].contains("hausdorff")) {
        if (k + 1 == vs.size()) s.fail(g + ".hausdorff", "the last vertex starts no piece");
        s.number(vs[k]["hausdorff"], g + ".hausdorff", 1e-300, kMaxCoordinate);
      }
      s.number(vs[k]["x"], g + ".x", -kMaxCoordinate, kMaxCoordinate);
      s.number(vs[k]["y"], g + ".y", -kMaxCoordinate, kMaxCoordinate);
      q_values(vs[k]["q"], g + ".q", qn, qwhat);
      s.boolean(vs[k]["certified"], g + ".certified");
      s.number_or_null(vs[k]["residual"], g + ".residual", 0.0, 1e300);
    }
    s.text(arc["start"], f + ".start");
    s.array(arc["stop"], f + ".stop");
    if (arc["stop"].size() != 2) s.fail(f + ".stop", "must be [forward, backward]");
    s.stop(arc["stop"][0], f + ".stop[0]", n);
    s.stop(arc["stop"][1], f + ".stop[1]", n);
    s.boolean(arc["closed"], f + ".closed");
    refs(arc["end_points"], f + ".end_points", 2);
    if (arc.contains("border")) s.name<BorderRole>(arc["border"], f + ".border");
  }

  const json& eps = j["end_points"];
  for (std::size_t e = 0; e < eps.size(); ++e) {
    const std::string f = Schema::item("end_points", e);
    const json& ep = eps[e];
    s.fields(ep, f, {"id", "branch", "x", "y", "q", "leading", "arcs", "certified", "used_as_start"});
    s.integer(ep["branch"], f + ".branch", 0, 1 << 20);
    s.number(ep["x"], f + ".x", -kMaxCoordinate, kMaxCoordinate);
    s.number(ep["y"], f + ".y", -kMaxCoordinate, kMaxCoordinate);
    const json& lead = s.array(ep["leading"], f + ".leading");
    for (std::size_t c = 0; c < lead.size(); ++c) constraint(lead[c], Schema::item(f + ".leading", c));
    const bool fold = !lead.empty() && lead[0]["kind"] == "singular";
    const std::size_t want = fold ? 2 : std::size_t(n - 4);
    if (lead.size() != want)
      s.fail(f + ".leading", std::to_string(lead.size()) + " constraints, expected " + std::to_string(want) +
                                 (fold ? " (a fold end: singular and one constraint)" : " (n - 4)"));
    q_values(ep["q"], f + ".q", fold ? 2 * q3 : q3, fold ? "3n and the kernel vector" : "3n");
    refs(ep["arcs"], f + ".arcs", 64);
    s.boolean(ep["certified"], f + ".certified");
    s.boolean(ep["used_as_start"], f + ".used_as_start");
  }

  const json& cs = j["crossings"];
  for (std::size_t c = 0; c < cs.size(); ++c) {
    const std::string f = Schema::item("crossings", c);
    const json& cr = cs[c];
    s.fields(cr, f, {"id", "x", "y", "arcs", "branches", "q", "solved", "certified", "probes"});
    s.number(cr["x"], f + ".x", -kMaxCoordinate, kMaxCoordinate);
    s.number(cr["y"], f + ".y", -kMaxCoordinate, kMaxCoordinate);
    refs(cr["arcs"], f + ".arcs", 2);
    if (cr["arcs"].size() != 2) s.fail(f + ".arcs", "must name two arcs");
    s.array(cr["branches"], f + ".branches");
    if (cr["branches"].size() != 2) s.fail(f + ".branches", "must name two branches");
    for (std::size_t k = 0; k < 2; ++k) s.integer(cr["branches"][k], Schema::item(f + ".branches", k), 0, 1 << 20);
    s.array(cr["q"], f + ".q");
    if (cr["q"].size() != 2) s.fail(f + ".q", "must hold the two IK solutions");
    for (std::size_t k = 0; k < 2; ++k) q_values(cr["q"][k], Schema::item(f + ".q", k), q3, "3n");
    s.boolean(cr["solved"], f + ".solved");
    s.boolean(cr["certified"], f + ".certified");
    const json& probes = s.array(cr["probes"], f + ".probes");
    for (std::size_t p = 0; p < probes.size(); ++p) {
      const std::string g = Schema::item(f + ".probes", p);
      s.fields(probes[p], g, {"arc", "direction", "s", "H_over_T2", "stop"});
      const long arc = s.integer(probes[p]["arc"], g + ".arc", 0, 1L << 30);
      if (arc != cr["arcs"][0].get<long>() && arc != cr["arcs"][1].get<long>()) s.fail(g + ".arc", "is not one of the crossing's arcs");
      s.name<Direction>(probes[p]["direction"], g + ".direction");
      const json& sv = s.array(probes[p]["s"], g + ".s");
      s.numbers(sv, g + ".s", sv.size(), 0.0, kMaxCoordinate);
      const json& H = s.array(probes[p]["H_over_T2"], g + ".H_over_T2");
      if (H.size() != sv.size()) s.fail(g + ".H_over_T2", "one row per entry of 's'");
      for (std::size_t k = 0; k < H.size(); ++k) s.numbers(H[k], Schema::item(g + ".H_over_T2", k), std::size_t(n), 0.0, 1e300, true);
      s.name<ProbeStop>(probes[p]["stop"], g + ".stop");
    }
  }

  const json& sps = j["singular_points"];
  for (std::size_t p = 0; p < sps.size(); ++p) {
    const std::string f = Schema::item("singular_points", p);
    const json& sp = sps[p];
    s.fields(sp, f, {"id", "branch", "x", "y", "q", "source", "on_curve"});
    s.integer(sp["branch"], f + ".branch", 0, 1 << 20);
    s.number(sp["x"], f + ".x", -kMaxCoordinate, kMaxCoordinate);
    s.number(sp["y"], f + ".y", -kMaxCoordinate, kMaxCoordinate);
    const json& q = s.array(sp["q"], f + ".q");
    if (q.size() != q3 && q.size() != 2 * q3) s.fail(f + ".q", std::to_string(q.size()) + " numbers, expected 3n or 6n");
    q_values(q, f + ".q", q.size(), "3n or 6n");
    s.text(sp["source"], f + ".source");
    s.boolean(sp["on_curve"], f + ".on_curve");
  }

  const auto polygon = [&](const json& v, const std::string& f) {
    s.array(v, f);
    for (std::size_t k = 0; k < v.size(); ++k) s.numbers(v[k], Schema::item(f, k), 2, -kMaxCoordinate, kMaxCoordinate);
  };
  const json& rs = j["regions"];
  for (std::size_t r = 0; r < rs.size(); ++r) {
    const std::string f = Schema::item("regions", r);
    const json& rg = rs[r];
    s.fields(rg, f, {"id", "branch", "polygon", "holes", "area", "arcs"});
    s.integer(rg["branch"], f + ".branch", 0, 1 << 20);
    polygon(rg["polygon"], f + ".polygon");
    const json& holes = s.array(rg["holes"], f + ".holes");
    for (std::size_t h = 0; h < holes.size(); ++h) polygon(holes[h], Schema::item(f + ".holes", h));
    s.number(rg["area"], f + ".area", 0.0, 4.0 * kMaxCoordinate * kMaxCoordinate);
    refs(rg["arcs"], f + ".arcs", arcs.size());
  }
  s.number(j["union_area"], "union_area", 0.0, 4.0 * kMaxCoordinate * kMaxCoordinate);
  check_timings_counts_notes(s, j);
}

}  // namespace catena::workspace
