// catena.Report: a traced slice (workspace/report.hpp; its JSON form is docs/report.md), with the
// arcs' vertices, the points and the regions as numpy arrays.
#include <nanobind/stl/map.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <fstream>
#include <sstream>

#include "catena/report/report.hpp"
#include "common.hpp"

namespace catena::python {

using namespace catena::workspace;

namespace {

std::vector<std::pair<std::string, int>> leading(const std::vector<Leading>& l) {
  std::vector<std::pair<std::string, int>> out;
  for (const auto& c : l) out.emplace_back(to_string(c.kind), c.cable);
  return out;
}

Array<double> xy_of(const std::vector<std::array<double, 2>>& p) {
  std::vector<double> flat;
  for (const auto& v : p) flat.insert(flat.end(), {v[0], v[1]});
  return to_numpy(std::move(flat), {p.size(), 2});
}

// Points of any kind with x, y as an (m, 2) array.
template <class P>
Array<double> xy_points(const std::vector<P>& ps) {
  std::vector<double> flat;
  for (const auto& p : ps) flat.insert(flat.end(), {p.x, p.y});
  return to_numpy(std::move(flat), {ps.size(), 2});
}

Report report_from_text(const std::string& text, const std::string& name) {
  try {
    return report_from_json_text(text);
  } catch (const std::exception& e) {
    throw InputError(name + ": " + e.what());
  }
}

}  // namespace

void bind_report(nb::module_& m) {
  nb::class_<Arc>(m, "Arc",
                  "A border arc (or a singular curve): its constraints at their bound all along it, and its "
                  "vertices. vertices[k] = (x, y) [m]; q[k] the IK unknowns there (Fx_i, Fz_i, L0_i per cable, "
                  "then on a singular curve the kernel vector; for stationary pieces (n > 6) mu and lambda).")
      .def_ro("id", &Arc::id)
      .def_ro("branch", &Arc::branch, "index of the start pose's IK solution it descends from")
      .def_prop_ro("kind", [](const Arc& a) { return to_string(a.kind); }, "tension | length | altitude | slack | singular")
      .def_prop_ro("leading", [](const Arc& a) { return leading(a.leading); },
                   "[(kind, cable)]: the constraints at their bound (cables 1..n; 0 for singular)")
      .def_prop_ro("vertices", [](const Arc& a) {
        std::vector<double> flat;
        for (const auto& v : a.vertices) flat.insert(flat.end(), {v.x, v.y});
        return to_numpy(std::move(flat), {a.vertices.size(), 2});
      }, "(k, 2): the polyline x, y [m]", nb::rv_policy::automatic)
      .def_prop_ro("q", [](const Arc& a) {
        std::vector<std::vector<double>> rows;
        for (const auto& v : a.vertices) rows.push_back(v.q);
        return rows_to_numpy(rows, 0);
      }, "(k, m): the IK unknowns at each vertex", nb::rv_policy::automatic)
      .def_prop_ro("certified", [](const Arc& a) {
        std::vector<char> f;
        for (const auto& v : a.vertices) f.push_back(v.certified);
        return to_numpy_bool(f);
      }, "(k,): the tracer's Kantorovich certificate of each vertex (verify re-proves them: catena.verify)", nb::rv_policy::automatic)
      .def_prop_ro("residual", [](const Arc& a) {
        std::vector<double> r;
        for (const auto& v : a.vertices) r.push_back(v.residual);
        return to_numpy(std::move(r), {a.vertices.size()});
      }, "(k,): |f|_inf of the arc's system at each vertex", nb::rv_policy::automatic)
      .def_prop_ro("hausdorff", [](const Arc& a) {
        std::vector<double> h;
        for (std::size_t k = 0; k + 1 < a.vertices.size(); ++k) h.push_back(a.vertices[k].hausdorff);
        return to_numpy(std::move(h), {h.size()});
      }, "(k - 1,): certified reports: the stated bound on the distance between each segment and the true "
         "curve [m] (0 when not stated)", nb::rv_policy::automatic)
      .def_ro("start", &Arc::start, "how it started (extremal x+, end-point N, split of arc N, ...)")
      .def_prop_ro("stop", [](const Arc& a) { return std::make_pair(to_string(a.stop_forward), to_string(a.stop_backward)); },
                   "(forward, backward): why the continuation ended each way")
      .def_ro("closed", &Arc::closed)
      .def_ro("end_points", &Arc::end_points, "ids of the end-points at its ends")
      .def_prop_ro("border", [](const Arc& a) { return to_string(a.border); }, "n > 6: outer | interior | mixed | outside | none; '' for 6 cables")
      .def("__repr__", [](const Arc& a) {
        std::string l;
        for (const auto& c : a.leading) l += " " + to_string(c.kind) + " " + std::to_string(c.cable);
        return "<catena.Arc " + std::to_string(a.id) + ":" + l + ", branch " + std::to_string(a.branch) + ", " +
               std::to_string(a.vertices.size()) + " vertices>";
      });

  nb::class_<EndPoint>(m, "EndPoint", "A pose where two constraints are at their bounds: arcs meet there.")
      .def_ro("id", &EndPoint::id)
      .def_ro("branch", &EndPoint::branch)
      .def_ro("x", &EndPoint::x)
      .def_ro("y", &EndPoint::y)
      .def_prop_ro("q", [](const EndPoint& e) { return to_numpy(e.q, {e.q.size()}); }, nb::rv_policy::automatic)
      .def_prop_ro("leading", [](const EndPoint& e) { return leading(e.leading); })
      .def_ro("arcs", &EndPoint::arcs)
      .def_ro("certified", &EndPoint::certified);

  nb::class_<Crossing>(m, "Crossing", "Where two arcs with different IK solutions cross (the paper's point M).")
      .def_ro("id", &Crossing::id)
      .def_ro("x", &Crossing::x)
      .def_ro("y", &Crossing::y)
      .def_ro("arcs", &Crossing::arcs)
      .def_ro("branches", &Crossing::branches)
      .def_prop_ro("q", [](const Crossing& c) { return rows_to_numpy(c.q, 0); }, "(2, m): the IK solution of each arc", nb::rv_policy::automatic)
      .def_ro("solved", &Crossing::solved)
      .def_ro("certified", &Crossing::certified);

  nb::class_<SingularPoint>(m, "SingularPoint", "Where a motion along an axis could not continue (a fold).")
      .def_ro("id", &SingularPoint::id)
      .def_ro("branch", &SingularPoint::branch)
      .def_ro("x", &SingularPoint::x)
      .def_ro("y", &SingularPoint::y)
      .def_prop_ro("q", [](const SingularPoint& s) { return to_numpy(s.q, {s.q.size()}); }, nb::rv_policy::automatic)
      .def_ro("source", &SingularPoint::source)
      .def_ro("on_curve", &SingularPoint::on_curve);

  nb::class_<Region>(m, "Region", "A bounded face of the arrangement of the arcs that lies in the workspace, on one "
                                  "sheet of IK solutions (floating-point classification).")
      .def_ro("id", &Region::id)
      .def_ro("branch", &Region::branch, "the sheet of IK solutions")
      .def_prop_ro("polygon", [](const Region& r) { return xy_of(r.polygon); }, "(k, 2): counter-clockwise [m]", nb::rv_policy::automatic)
      .def_prop_ro("holes", [](const Region& r) {
        std::vector<Array<double>> h;
        for (const auto& p : r.holes) h.push_back(xy_of(p));
        return h;
      }, "[(k, 2)]", nb::rv_policy::automatic)
      .def_ro("area", &Region::area, "polygon minus holes [m^2]")
      .def_ro("arcs", &Region::arcs, "the arcs its outer border runs along");

  nb::class_<Report>(m, "Report",
                     "A traced slice of the workspace (docs/report.md): border arcs, their end-points, crossings, "
                     "singular points, regions, counts, timings and notes. to_json() gives the document "
                     "`catena trace -o` writes; Report.from_json reads one back (checked against the schema).")
      .def_ro("robot", &Report::robot)
      .def_ro("cables", &Report::cables)
      .def_prop_ro("slice", [](const Report& r) {
        const Slice& s = r.slice;
        nb::dict d;
        d["z"] = s.z;
        d["orientation"] = to_numpy(s.orientation, {3, 3});
        d["T"] = s.T;
        d["start"] = nb::make_tuple(s.start_x, s.start_y);
        d["L_max"] = s.L_max > 0.0 ? nb::cast(s.L_max) : nb::none();
        d["h"] = s.has_h ? nb::cast(s.h) : nb::none();
        d["model"] = to_string(s.model);
        d["tension"] = to_string(s.tension);
        d["certified"] = s.certified;
        d["step"] = s.step;
        return d;
      }, "z, orientation (3 x 3), T, start, L_max, h, model (sagging | ideal), tension (B | A), certified, step", nb::rv_policy::automatic)
      .def_prop_ro("certified", [](const Report& r) { return r.slice.certified; },
                   "True only when verify proved every item of the report")
      .def_prop_ro("anchors", [](const Report& r) {
        std::vector<double> flat;
        for (const auto& a : r.anchors) flat.insert(flat.end(), a.begin(), a.end());
        return to_numpy(std::move(flat), {r.anchors.size(), 3});
      }, "(n, 3): the A_i [m]", nb::rv_policy::automatic)
      .def_ro("arcs", &Report::arcs, nb::rv_policy::reference_internal)
      .def_ro("end_points", &Report::end_points, nb::rv_policy::reference_internal)
      .def_ro("crossings", &Report::crossings, nb::rv_policy::reference_internal)
      .def_ro("singular_points", &Report::singular_points, nb::rv_policy::reference_internal)
      .def_ro("regions", &Report::regions, nb::rv_policy::reference_internal)
      .def_prop_ro("end_point_xy", [](const Report& r) { return xy_points(r.end_points); }, "(m, 2)", nb::rv_policy::automatic)
      .def_prop_ro("crossing_xy", [](const Report& r) { return xy_points(r.crossings); }, "(m, 2)", nb::rv_policy::automatic)
      .def_prop_ro("singular_xy", [](const Report& r) { return xy_points(r.singular_points); }, "(m, 2)", nb::rv_policy::automatic)
      .def_ro("union_area", &Report::union_area, "area of the union of the regions over all sheets [m^2]")
      .def_ro("timings", &Report::timings, "seconds per stage")
      .def_ro("counts", &Report::counts)
      .def_ro("notes", &Report::notes, "what was approximated or left undecided")
      .def("to_json", [](const Report& r) { return to_json_text(r); },
           "The report as JSON text, schema catena-workspace-report/1 (what `catena trace -o` writes).")
      .def_static("from_json", [](const std::string& text) { return report_from_text(text, "report"); },
                  nb::arg("text"), "A report from its JSON text; catena.InputError names the field that is wrong.")
      .def_static("load", [](const std::string& path) {
        std::ifstream in(path);
        if (!in) throw InputError("cannot read report " + path);
        std::stringstream ss;
        ss << in.rdbuf();
        return report_from_text(ss.str(), path);
      }, nb::arg("path"), "A report file written by `catena trace` or Report.save.")
      .def("polylines_csv", [](const Report& r) { return polylines_csv(r); },
           "One row per vertex: arc,branch,kind,leading,index,x,y,certified.")
      .def("__repr__", [](const Report& r) {
        std::ostringstream os;
        os << "<catena.Report " << r.robot << " z = " << r.slice.z << " m, T = " << r.slice.T << " N: "
           << r.arcs.size() << " arcs, " << r.regions.size() << " regions, area " << r.union_area << " m^2"
           << (r.slice.certified ? ", certified" : ", not certified") << ">";
        return os.str();
      });
}

}  // namespace catena::python
