// catena trace ROBOT: the certified border of a horizontal slice of the workspace (paper III).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <sstream>

#include "catena/robots/robot.hpp"
#include "catena/robots/robot_checks.hpp"
#include "catena/verify/certificate.hpp"
#include "catena/verify/verify.hpp"
#include "catena/workspace/redundant.hpp"
#include "catena/workspace/tracer.hpp"
#include "command.hpp"
#include "common.hpp"
#include "output.hpp"

namespace {

using catena::app::InputError;

struct TraceArgs {
  std::string robot, output;
  // Not given: the robot file's value (L_max, h: none when the file has none, or with --no-lmax, --no-hmin).
  std::optional<double> z, T, lmax, hmin;
  double step = 0.25;
  std::string start;
  bool ideal = false, fixed_step = false, exact = false, no_singular = false, no_regions = false;
  bool no_lmax = false, no_hmin = false;
  int threads = 1;
};

double finite(double v, const std::string& opt) {
  if (!std::isfinite(v)) throw InputError(opt + " must be a finite number");
  return v;
}

// Options to tracer options, with the robot file's defaults.
catena::workspace::TraceOptions trace_options(const TraceArgs& a, const catena::Robot& r) {
  catena::workspace::TraceOptions o;
  o.z = a.z ? finite(*a.z, "--z") : r.slice.z;
  o.rpy = r.slice.rpy;
  o.T = a.T ? finite(*a.T, "--T") : r.tension_limit;
  if (const std::string p = catena::tension_limit_problem(r, o.T); !p.empty()) throw InputError("--T: " + p);
  o.start_x = r.slice.start.x();
  o.start_y = r.slice.start.y();
  if (!a.start.empty()) {
    std::istringstream is(a.start);
    double x, y;
    char comma;
    const bool parsed = bool(is >> x >> comma >> y) && comma == ',';
    if (!parsed || !(is >> std::ws).eof())
      throw InputError("--start must be x,y (got '" + a.start + "')");
    o.start_x = finite(x, "--start x");
    o.start_y = finite(y, "--start y");
  }
  if (const std::string p = catena::pose_problem(r, {o.start_x, o.start_y, o.z}, o.rpy); !p.empty()) {
    char pose[96];
    std::snprintf(pose, sizeof pose, "(%g, %g, %g)", o.start_x, o.start_y, o.z);
    throw InputError(std::string("the start pose ") + pose + ": " + p);
  }
  if (a.lmax && a.no_lmax) throw InputError("--lmax and --no-lmax exclude each other");
  if (a.hmin && a.no_hmin) throw InputError("--hmin and --no-hmin exclude each other");
  if (a.lmax) {
    o.L_max = finite(*a.lmax, "--lmax");
    if (!(o.L_max > 0.0 && o.L_max <= 1e4)) throw InputError("--lmax must lie in (0, 1e4] m");
  } else if (!a.no_lmax) {
    o.L_max = r.slice.L_max;  // infinite: none
  }
  if (a.hmin) {
    o.h_min = finite(*a.hmin, "--hmin");
    if (!(std::fabs(o.h_min) <= 1e4)) throw InputError("--hmin must lie in [-1e4, 1e4] m");
  } else if (!a.no_hmin) {
    o.h_min = r.slice.h_min;  // -infinite: none
  }
  o.ideal = a.ideal;
  o.certified = !a.fixed_step;
  o.exact_tension = a.exact;
  // The certified step starts at a quarter of --step and halves down to step_min (1e-6 m), where a
  // failure means a singular point: a largest step near step_min would report singular points
  // everywhere, and one of a micrometre would take days.
  o.step = finite(a.step, "--step");
  if (!(o.step >= 0.01 && o.step <= 10.0)) throw InputError("--step must lie in [0.01, 10] m");
  if (a.threads < 1 || a.threads > 256) throw InputError("--threads must lie in 1..256");
  o.threads = a.threads;
  o.singular_curves = !a.no_singular;
  o.regions = !a.no_regions;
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
  // 7 cables: the redundant tracer exists but does not finish its extremal searches.
  if (robot.n() != 6 && robot.n() != 8)
    throw InputError(robot.name + ": the tracer handles robots of 6 or 8 cables, this one has " + std::to_string(robot.n()));
  const bool redundant = catena::workspace::is_redundant(robot);  // n > 6: paper section IV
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
    rep = redundant ? catena::workspace::trace_redundant(robot, o) : catena::workspace::trace(robot, o);
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
  if (rep.slice.certified) {
    if (redundant)
      catena::app::verify_or_note(rep, robot, a.threads);
    else
      catena::app::certify_by_verify(rep, robot, a.threads);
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
     [](CLI::App& sub) -> std::function<int()> {
       auto a = std::make_shared<TraceArgs>();
       sub.add_option("robot", a->robot, "robot file, or the name of a robot in robots/")->required();
       sub.add_option("--z", a->z, "altitude of the slice [m] (default: the robot file's)");
       sub.add_option("--T", a->T, "tension limit [N] (default: the robot file's)");
       sub.add_option("--start", a->start, "start pose x,y [m] (default: the robot file's)");
       sub.add_option("--lmax", a->lmax, "limit on the unstrained cable lengths [m] (default: the robot file's slice.L_max)");
       sub.add_option("--hmin", a->hmin, "lowest admissible cable altitude [m] (default: the robot file's slice.h_min)");
       sub.add_flag("--no-lmax", a->no_lmax, "no length limit, whatever the robot file says");
       sub.add_flag("--no-hmin", a->no_hmin, "no altitude limit, whatever the robot file says");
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

// A report is called certified only when verify/, which trusts nothing the tracer proved,
// accepts every item of it; otherwise it goes out marked uncertified, with the count refused.
void certify_by_verify(Report& rep, const Robot& robot, int threads) {
  verify::VerifyOptions vo;
  vo.robot = &robot;
  vo.threads = threads;
  vo.progress = [](const std::string& stage, const std::string& msg) { progress(stage, msg); };
  verify::VerificationResult v;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    v = verify::verify_certificate(rep, vo);
  } catch (const verify::InputError& e) {
    throw InputError(e.what());
  }
  rep.timings["verify"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  rep.counts["verified_items"] = v.certified + v.not_certified;
  rep.counts["verified_certified"] = v.certified;
  rep.counts["verified_not_certified"] = v.not_certified;
  // Per kind (vertex, piece, end_point, crossing, arc, border, ...): what a reader of the report
  // needs to see which part of it verify could not prove.
  for (const auto& [kind, cn] : v.by_kind) {
    rep.counts["verified_" + kind] = cn.first;
    rep.counts["verified_" + kind + "_refused"] = cn.second;
  }
  if (!v.all_certified()) {
    rep.slice.certified = false;
    rep.notes.push_back("verify refused " + std::to_string(v.not_certified) + " of " +
                        std::to_string(v.certified + v.not_certified) +
                        " items (catena verify lists them): the report is not certified");
  } else {
    std::ostringstream os;
    os << "verify (double intervals) certified all " << v.certified
       << " items; Hausdorff bound of the polygon to the true border " << v.hausdorff << " m";
    rep.notes.push_back(os.str());
  }
}

void verify_or_note(Report& rep, const Robot& robot, int threads) {
  try {
    certify_by_verify(rep, robot, threads);
  } catch (const InputError& e) {
    rep.slice.certified = false;  // verify cannot re-prove it: the report is not called certified
    rep.notes.push_back(std::string("not verified: ") + e.what());
  }
}

}  // namespace catena::app
