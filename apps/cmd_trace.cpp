// catena trace ROBOT: the certified border of a horizontal slice of the workspace (paper III).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <sstream>

#include "catena/certify/certify.hpp"
#include "catena/robots/robot.hpp"
#include "catena/workspace/trace_request.hpp"
#include "command.hpp"
#include "common.hpp"
#include "output.hpp"
#include "slice_args.hpp"

namespace {

using catena::app::InputError;

struct TraceArgs {
  std::string robot, output;
  catena::app::SliceArgs slice;
  double step = 0.25;
  bool fixed_step = false, no_singular = false, no_regions = false;
  int threads = 1;
};

// Options to tracer options, with the robot file's defaults (workspace/trace_request.hpp).
catena::workspace::TraceOptions trace_options(const TraceArgs& a, const catena::Robot& r) {
  catena::workspace::TraceRequest q = catena::app::slice_request(a.slice);
  q.certified = !a.fixed_step;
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
  const catena::workspace::TraceOptions o = trace_options(a, robot);
  // Both outputs are checked and opened before the work: the report and its polylines beside it.
  const std::filesystem::path out(a.output);
  if (out.extension() == ".csv")
    throw InputError("-o " + a.output + ": the report is JSON and its polylines go beside it as .csv; name it .json");
  std::filesystem::path csv = out;
  csv.replace_extension(".csv");
  catena::app::OutputFile json_file(out), csv_file(csv);
  if (json_file.target().lexically_normal() == csv_file.target().lexically_normal())
    throw InputError("-o " + a.output + ": the report and its polylines " + csv.string() + " are the same file");
  catena::workspace::Report rep;
  try {
    rep = catena::verify::trace(robot, o);
  } catch (const catena::verify::InputError& e) {
    throw InputError(e.what());
  }
  catena::app::commit({{&json_file, catena::workspace::to_json_text(rep)},
                       {&csv_file, catena::workspace::polylines_csv(rep)}});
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
     [](catena::app::Options& sub) -> std::function<int()> {
       auto a = std::make_shared<TraceArgs>();
       sub.option("robot", a->robot, "robot file, or the name of a robot in robots/").required();
       catena::app::add_slice_options(sub, a->slice);
       sub.flag("--float", a->fixed_step, "fixed step, no Kantorovich certificate");
       sub.option("--step", a->step, "largest step (--float: the step) [m]").show_default();
       sub.option("--threads", a->threads, "threads").show_default();
       sub.flag("--no-singular", a->no_singular, "do not trace singular curves");
       sub.flag("--no-regions", a->no_regions, "do not build the regions");
       sub.option("-o,--output", a->output, "report (JSON; the polylines go to the same name .csv)").required();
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
