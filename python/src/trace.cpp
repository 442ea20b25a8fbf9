// catena.trace: a slice traced and, when certified, verified, as `catena trace` does
// (verify/certify.hpp), with the command's options as keyword arguments.
#include <nanobind/stl/array.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>

#include "catena/certify/certify.hpp"
#include "catena/workspace/trace_request.hpp"
#include "common.hpp"

namespace catena::python {

namespace {

workspace::Report trace(const Robot& robot, std::optional<double> z, std::optional<double> T,
                        std::optional<std::array<double, 2>> start, std::optional<std::array<double, 3>> rpy_deg,
                        std::optional<double> lmax,
                        std::optional<double> hmin, bool no_lmax, bool no_hmin, bool ideal, bool certified, bool exact_tension, double step,
                        int threads, bool singular_curves, bool regions, nb::object progress) {
  workspace::TraceRequest q;
  q.z = z;
  q.T = T;
  q.start = start;
  q.rpy_deg = rpy_deg;
  q.L_max = lmax;
  q.h_min = hmin;
  q.no_L_max = no_lmax;
  q.no_h_min = no_hmin;
  q.ideal = ideal;
  q.certified = certified;
  q.exact_tension = exact_tension;
  q.step = step;
  q.threads = threads;
  q.singular_curves = singular_curves;
  q.regions = regions;
  workspace::TraceOptions o;
  try {
    o = workspace::trace_options(robot, q);
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
  Hook hook(std::move(progress));
  o.progress = hook.progress();
  o.cancelled = hook.cancelled();
  return run_released(hook, [&] { return verify::trace(robot, o); });
}

}  // namespace

void bind_trace(nb::module_& m) {
  m.def("trace", &trace, nb::arg("robot"), nb::kw_only(), nb::arg("z") = nb::none(), nb::arg("T") = nb::none(),
        nb::arg("start") = nb::none(), nb::arg("rpy_deg") = nb::none(), nb::arg("lmax") = nb::none(), nb::arg("hmin") = nb::none(), nb::arg("no_lmax") = false, nb::arg("no_hmin") = false,
        nb::arg("ideal") = false, nb::arg("certified") = true, nb::arg("exact_tension") = false,
        nb::arg("step") = 0.25, nb::arg("threads") = 1, nb::arg("singular_curves") = true,
        nb::arg("regions") = true, nb::arg("progress") = nb::none(),
        "Traces the border of a horizontal slice of the workspace, as `catena trace` (the same report JSON for "
        "the same options).\n\n"
        "z [m], T [N], start (x, y) [m], rpy_deg (roll, pitch, yaw) [deg]: default the robot file's slice; "
        "lmax: limit on the unstrained lengths "
        "[m]; hmin: lowest admissible cable altitude [m] (both default to the robot file's slice.L_max, "
        "slice.h_min; no_lmax, no_hmin lift them); ideal: massless inextensible cables; certified=False "
        "is `--float` (fixed step, nothing proven); exact_tension bounds the tension at the winch A instead of "
        "the paper's H_j at B; step: largest step (the step when not certified) [m]; threads; "
        "singular_curves, regions: those stages on or off.\n\n"
        "A certified trace is then verified (verify re-proves every item from the robot file alone): "
        "Report.certified stays True only if every item is proven; counts['verified_*'] and notes say what "
        "was not. progress(stage, message) is called as the command prints its progress lines. The GIL is "
        "released while it runs; Ctrl-C (KeyboardInterrupt) stops it at its next step. Bad options raise "
        "catena.InputError with the command's message.");
}

}  // namespace catena::python
