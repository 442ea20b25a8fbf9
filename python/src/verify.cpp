// catena.verify and catena.compare: a report proven again from the robot file alone
// (verify/certificate.hpp: its items and the report as a whole), and two reports compared (verify/compare.hpp).
#include <nanobind/stl/map.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/tuple.h>
#include <nanobind/stl/vector.h>

#include "catena/certify/certify.hpp"
#include "catena/verify/certificate.hpp"
#include "catena/verify/compare.hpp"
#include "catena/verify/json.hpp"
#include "catena/verify/verify.hpp"
#include "common.hpp"

namespace catena::python {

using namespace catena::verify;

namespace {

VerificationResult verify(const workspace::Report& rep, const Robot* robot, const std::string& robot_file,
                          int precision, int threads, double tolerance, double max_tolerance, double max_hausdorff,
                          int max_bisections, bool pieces, bool hansen_sengupta, nb::object progress) {
  VerifyOptions o;
  o.precision = precision;
  o.threads = threads;
  o.tolerance = tolerance;
  o.max_tolerance = max_tolerance;
  o.max_hausdorff = max_hausdorff;
  o.max_bisections = max_bisections;
  o.pieces = pieces;
  o.hansen_sengupta = hansen_sengupta;
  o.robot = robot;
  o.robot_file = robot_file;
  check_options(o);
  Hook hook(std::move(progress));
  o.progress = hook.progress();
  o.cancelled = hook.cancelled();
  return run_released(hook, [&] { return verify_certificate(rep, o); });
}

}  // namespace

void bind_verify(nb::module_& m) {
  nb::class_<ItemResult>(m, "VerifiedItem",
                         "What verify proved of one item of a report. certified: a box around the reported "
                         "numbers holds exactly one solution of the item's own system (pieces: a tube for every "
                         "parameter value; border: the multipliers' signs), in outward-rounded intervals.")
      .def_prop_ro("kind", [](const ItemResult& i) { return std::string(to_string(i.kind)); },
                   "vertex | piece | end_point | crossing | singular_point | arc | border | topology | region | "
                   "regions | branches")
      .def_ro("arc", &ItemResult::arc, "arc id (vertices, pieces, arcs, border), -1 otherwise")
      .def_ro("index", &ItemResult::index, "vertex / piece index within the arc, or the item's id")
      .def_ro("certified", &ItemResult::certified)
      .def_ro("reason", &ItemResult::reason, "why not, when not certified")
      .def_ro("note", &ItemResult::note, "what a certified item proved beyond its kind")
      .def_ro("radius", &ItemResult::radius, "bound on |true - reported| in x, y [m]")
      .def_ro("radius_q", &ItemResult::radius_q, "the same for the IK unknowns, relative")
      .def_ro("tolerance", &ItemResult::tolerance, "point items: the relative box radius that proved them")
      .def_ro("hausdorff", &ItemResult::hausdorff, "pieces and arcs: bound on the distance to the true border [m]")
      .def_ro("boxes", &ItemResult::boxes, "pieces: number of tubes")
      .def_ro("x", &ItemResult::x)
      .def_ro("y", &ItemResult::y)
      .def("__repr__", [](const ItemResult& i) {
        return std::string("<catena.VerifiedItem ") + to_string(i.kind) + " arc " + std::to_string(i.arc) + " index " +
               std::to_string(i.index) + (i.certified ? ": certified>" : ": not certified>");
      });

  nb::class_<VerificationResult>(m, "Verification", "The result of catena.verify: one VerifiedItem per item.")
      .def_ro("precision", &VerificationResult::precision)
      .def_ro("method", &VerificationResult::method)
      .def_ro("items", &VerificationResult::items, nb::rv_policy::reference_internal)
      .def_ro("certified", &VerificationResult::certified, "number of items certified")
      .def_ro("not_certified", &VerificationResult::not_certified, "number of items not certified")
      .def_prop_ro("by_kind", [](const VerificationResult& r) {
        std::map<std::string, std::pair<int, int>> by;
        for (const auto& [k, n] : r.by_kind) by[to_string(k)] = n;
        return by;
      }, "kind -> (certified, not certified)")
      .def_ro("hausdorff", &VerificationResult::hausdorff, "max over certified arcs [m]")
      .def_prop_ro("all_certified", &VerificationResult::all_certified)
      .def_prop_ro("certified_flags", [](const VerificationResult& r) {
        std::vector<char> f;
        for (const auto& i : r.items) f.push_back(i.certified);
        return to_numpy_bool(f);
      }, "(items,): certified, item by item", nb::rv_policy::automatic)
      .def("to_json", [](const VerificationResult& r) { return to_json(r).dump(1) + "\n"; },
           "What `catena verify -o` writes.");

  m.def("verify", &verify, nb::arg("report"), nb::kw_only(), nb::arg("robot") = nb::none(),
        nb::arg("robot_file") = "", nb::arg("precision") = 53, nb::arg("threads") = 1, nb::arg("tolerance") = 1e-9,
        nb::arg("max_tolerance") = 1e-8, nb::arg("max_hausdorff") = 0.0,
        nb::arg("max_bisections") = VerifyOptions{}.max_bisections, nb::arg("pieces") = true,
        nb::arg("hansen_sengupta") = false, nb::arg("progress") = nb::none(),
        "Proves every item of a report again, and the report as a whole (closed border, regions along the arcs, the start pose's branches), from the robot alone (`catena verify`): precision 53 (double "
        "intervals), 113 or 256 (MPFR bits). robot: a catena.Robot, or robot_file, or the shipped robot of the "
        "report's name. The GIL is released; Ctrl-C stops it after the items in progress.");

  nb::class_<ArcMatch>(m, "ArcMatch", "Two arcs matched by branch and leading constraints.")
      .def_ro("key", &ArcMatch::key)
      .def_ro("arc_a", &ArcMatch::arc_a)
      .def_ro("arc_b", &ArcMatch::arc_b)
      .def_ro("hausdorff", &ArcMatch::hausdorff, "sampled Hausdorff distance of the polylines [m]")
      .def_ro("vertices_a", &ArcMatch::vertices_a)
      .def_ro("vertices_b", &ArcMatch::vertices_b);

  nb::class_<Comparison>(m, "Comparison", "What differs between two reports (catena.compare).")
      .def_ro("matched", &Comparison::matched)
      .def_ro("only_a", &Comparison::only_a, "[(key, arc id)] of arcs in A only")
      .def_ro("only_b", &Comparison::only_b)
      .def_ro("branches_only_a", &Comparison::branches_only_a)
      .def_ro("branches_only_b", &Comparison::branches_only_b)
      .def_ro("area_a", &Comparison::area_a, "union area of A [m^2]")
      .def_ro("area_b", &Comparison::area_b)
      .def_ro("branch_area", &Comparison::branch_area, "[(branch, area A, area B)]")
      .def_ro("counts", &Comparison::counts, "[(name, A, B)]")
      .def_ro("max_hausdorff", &Comparison::max_hausdorff)
      .def("to_json", [](const Comparison& c) { return to_json(c).dump(1) + "\n"; });

  m.def("compare", &compare_reports, nb::arg("a"), nb::arg("b"),
        "Arcs matched by (branch, leading constraints) with their Hausdorff distances, what one report has and "
        "the other lacks, areas and counts (`catena compare`).");
}

}  // namespace catena::python
