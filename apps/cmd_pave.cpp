// catena pave ROBOT -o paving.json: the window of a slice cut into cells proven inside the
// workspace, proven outside it, or undecided (pave/pave.hpp, docs/paving.md).
#include <cstdio>
#include <sstream>

#include "catena/pave/pave.hpp"
#include "catena/robots/robot.hpp"
#include "command.hpp"
#include "common.hpp"
#include "output.hpp"
#include "slice_args.hpp"

namespace {

using catena::app::InputError;

struct PaveArgs {
  std::string robot, output, window;
  catena::app::SliceArgs slice;
  double min_cell = 0.01;
  int threads = 1;
};

int run_pave(const PaveArgs& a) {
  catena::Robot robot;
  try {
    robot = catena::load_robot(catena::app::resolve_robot(a.robot));
  } catch (const catena::RobotFileError& e) {
    throw InputError(e.what());
  }
  if (robot.n() != 6) throw InputError("catena pave handles robots of 6 cables (" + robot.name + " has " + std::to_string(robot.n()) + ")");
  catena::pave::PavingOptions po;
  if (!a.window.empty()) po.window = catena::app::parse_numbers<4>(a.window, "--window", "x0,x1,y0,y1 in metres");
  po.min_cell = a.min_cell;
  po.threads = a.threads;
  po.progress = [](const std::string& stage, const std::string& msg) { catena::app::progress(stage, msg); };
  catena::workspace::TraceOptions o;
  try {
    o = catena::workspace::trace_options(robot, catena::app::slice_request(a.slice));
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
  catena::app::OutputFile out(a.output);  // refused before the work, not after
  catena::workspace::Paving p;
  try {
    p = catena::pave::pave(robot, o, po);
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
  catena::app::commit({{&out, catena::workspace::to_json_text(p)}});
  std::ostringstream os;
  os << p.counts["cells"] << " cells: inside " << p.inside_area << " m^2, outside " << p.outside_area
     << " m^2, undecided " << p.undecided_area << " m^2; " << p.timings["total"] << " s";
  catena::app::progress("pave", os.str() + " -> " + a.output);
  return 0;
}

const bool registered = catena::app::register_command(
    {"pave", "cut a slice's window into cells proven inside or outside the workspace, or undecided",
     [](catena::app::Options& sub) -> std::function<int()> {
       auto a = std::make_shared<PaveArgs>();
       sub.option("robot", a->robot, "robot file, or the name of a robot in robots/").required();
       catena::app::add_slice_options(sub, a->slice);
       sub.option("--window", a->window, "x0,x1,y0,y1 [m] (default: derived, proven to contain the workspace)");
       sub.option("--min-cell", a->min_cell, "cells are not split below this side [m]").show_default();
       sub.option("--threads", a->threads, "threads").show_default();
       sub.option("-o,--output", a->output, "paving (JSON)").required();
       return [a] { return run_pave(*a); };
     }});

}  // namespace
