// catena trace ROBOT: the certified border of a horizontal slice of the workspace (paper III).
#include <cmath>
#include <filesystem>
#include <sstream>

#include "catena/robots/robot.hpp"
#include "catena/verify/certify.hpp"
#include "catena/workspace/trace_request.hpp"
#include "command.hpp"
#include "common.hpp"

namespace {

using catena::app::InputError;

struct TraceArgs {
  std::string robot, output;
  double z = NAN, T = NAN, lmax = NAN, hmin = NAN, step = 0.25;
  std::string start;
  bool ideal = false, fixed_step = false, exact = false, no_singular = false, no_regions = false;
  int threads = 1;
};

// Options to tracer options, with the robot file's defaults (workspace/trace_request.hpp).
catena::workspace::TraceOptions trace_options(const TraceArgs& a, const catena::Robot& r) {
  catena::workspace::TraceRequest q;
  if (!std::isnan(a.z)) q.z = a.z;
  if (!std::isnan(a.T)) q.T = a.T;
  if (!a.start.empty()) {
    std::istringstream is(a.start);
    double x, y;
    char comma;
    const bool parsed = bool(is >> x >> comma >> y) && comma == ',';
    if (!parsed || !(is >> std::ws).eof())
      throw InputError("--start must be x,y (got '" + a.start + "')");
    q.start = {x, y};
  }
  if (!std::isnan(a.lmax)) q.L_max = a.lmax;
  if (!std::isnan(a.hmin)) q.h_min = a.hmin;
  q.ideal = a.ideal;
  q.certified = !a.fixed_step;
  q.exact_tension = a.exact;
  q.step = a.step;
  q.threads = a.threads;
  q.singular_curves = !a.no_singular;
  q.regions = !a.no_regions;
  catena::workspace::TraceOptions o;
  try {
    o = catena::workspace::trace_options(r, q);
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
  o.progress = [](const std::string& stage, const std::string& msg) { catena::app::progress(stage, msg); };
  return o;
}

int run_trace(const TraceArgs& a) {
  catena::Robot robot;
  try {
    robot = catena::load_robot(catena::app::resolve_robot(a.robot));
  } catch (const catena::RobotFileError& e) {
    throw InputError(e.what());
  }
  catena::workspace::Report rep;
  try {
    rep = catena::verify::trace(robot, trace_options(a, robot));
  } catch (const catena::verify::InputError& e) {
    throw InputError(e.what());
  }
  const std::filesystem::path out(a.output);
  catena::app::write_file_atomically(out, catena::workspace::to_json_text(rep));
  std::filesystem::path csv = out;
  csv.replace_extension(".csv");
  catena::app::write_file_atomically(csv, catena::workspace::polylines_csv(rep));
  std::ostringstream os;
  os << rep.counts["arcs"] << " arcs, " << rep.counts["end_points"] << " end-points, " << rep.counts["crossings"]
     << " crossings, " << rep.counts["singular_points"] << " singular points, " << rep.counts["regions"]
     << " regions; " << rep.counts["certified_vertices"] << "/" << rep.counts["vertices"] << " vertices certified; "
     << rep.timings["total"] << " s";
  catena::app::progress("trace", os.str() + " -> " + out.string());
  return 0;
}

const bool registered = catena::app::register_command(
    {"trace", "trace the border of a horizontal slice of the workspace (certified by default)",
     [](CLI::App& sub) -> std::function<int()> {
       auto a = std::make_shared<TraceArgs>();
       sub.add_option("robot", a->robot, "robot file, or the name of a robot in robots/")->required();
       sub.add_option("--z", a->z, "altitude of the slice [m] (default: the robot file's)");
       sub.add_option("--T", a->T, "tension limit [N] (default: the robot file's)");
       sub.add_option("--start", a->start, "start pose x,y [m] (default: the robot file's)");
       sub.add_option("--lmax", a->lmax, "limit on the unstrained cable lengths [m] (default: none)");
       sub.add_option("--hmin", a->hmin, "lowest admissible cable altitude [m] (default: none)");
       sub.add_flag("--ideal", a->ideal, "ideal (massless, inextensible) cables");
       sub.add_flag("--float", a->fixed_step, "fixed step, no Kantorovich certificate");
       sub.add_flag("--exact-tension", a->exact, "bound the tension at the upper end A, not the paper's H_j");
       sub.add_option("--step", a->step, "largest step (--float: the step) [m]")->capture_default_str();
       sub.add_option("--threads", a->threads, "threads")->capture_default_str();
       sub.add_flag("--no-singular", a->no_singular, "do not trace singular curves");
       sub.add_flag("--no-regions", a->no_regions, "do not build the regions");
       sub.add_option("-o,--output", a->output, "report (JSON; the polylines go to the same name .csv)")->required();
       return [a] { return run_trace(*a); };
     }});

}  // namespace

namespace catena::app {

using workspace::Report;

namespace {
verify::VerifyOptions verify_options(int threads) {
  verify::VerifyOptions vo;
  vo.threads = threads;
  vo.progress = [](const std::string& stage, const std::string& msg) { progress(stage, msg); };
  return vo;
}
}  // namespace

void certify_by_verify(Report& rep, const Robot& robot, int threads) {
  try {
    verify::certify_by_verify(rep, robot, verify_options(threads));
  } catch (const verify::InputError& e) {
    throw InputError(e.what());
  }
}

void verify_or_note(Report& rep, const Robot& robot, int threads) {
  verify::verify_or_note(rep, robot, verify_options(threads));
}

}  // namespace catena::app
