// catena figures --paper: the paper's figures for MARIONET-CRANE into out/figures/, and the time
// per stage against the paper's. Figures that need what the trace did not find (a crossing for
// Fig. 3 and 4) are listed as not produced, with the reason.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <thread>

#include "catena/robots/robot.hpp"
#include "catena/workspace/tracer.hpp"
#include "command.hpp"
#include "output.hpp"
#include "common.hpp"

namespace catena::app {
std::string cogiro_figures(const std::filesystem::path& dir, int verify_threads);  // cmd_figures_cogiro.cpp
}

namespace {

namespace fs = std::filesystem;
using catena::app::InputError;

struct FigArgs {
  bool paper = false;
  std::string out = "out/figures";
  int threads = 0;  // of verify; 0: every core (the traces run on one thread, as their times say)
};

int verify_threads(const FigArgs& a) {
  if (a.threads > 256) throw InputError("--threads must lie in 0..256");
  if (a.threads > 0) return a.threads;
  return std::max(1u, std::thread::hardware_concurrency());
}

catena::workspace::Report run_trace(const catena::Robot& r, catena::workspace::TraceOptions o, const std::string& label,
                                    int threads) {
  o.progress = [label](const std::string& stage, const std::string& msg) { catena::app::progress(label + " " + stage, msg); };
  auto rep = catena::workspace::trace(r, o);
  // As `catena trace` does: a figure's report is called certified only if verify proves every item.
  if (rep.slice.certified) catena::app::certify_by_verify(rep, r, threads);
  return rep;
}

// "verify: all 1110 items proven" or "verify refused 3 of 1110 items", for the timing table.
std::string verified(const char* name, const catena::workspace::Report& rep) {
  const auto n = rep.counts.find("verified_items");
  if (n == rep.counts.end()) return std::string(name) + ": not verified (not a certified trace)\n";
  const long bad = rep.counts.at("verified_not_certified");
  char buf[200];
  if (bad == 0)
    std::snprintf(buf, sizeof buf, "%s: verify proved all %ld items (%.1f s)\n", name, n->second, rep.timings.at("verify"));
  else
    std::snprintf(buf, sizeof buf, "%s: verify refused %ld of %ld items: not certified (%.1f s)\n", name, bad, n->second,
                  rep.timings.at("verify"));
  return buf;
}

void save(const fs::path& p, const catena::workspace::Report& rep) {
  catena::app::write_file_atomically(p, catena::workspace::to_json_text(rep));
}

// A figure of the paper: the PNG of args' -o, and the same figure as SVG and PDF beside it.
void paper_plot(std::vector<std::string> args) {
  args.insert(args.end(), {"--also", "svg,pdf"});
  catena::app::run_plot(args);
}

int run_figures(const FigArgs& a) {
  if (!a.paper) throw InputError("figures: only --paper is implemented");
  verify_threads(a);  // bad --threads refused before the traces
  const catena::Robot r = catena::load_robot(catena::app::resolve_robot("marionet-crane"));
  const fs::path dir(a.out);
  fs::create_directories(dir);
  catena::workspace::TraceOptions o;
  o.z = r.slice.z;
  o.rpy = r.slice.rpy;
  o.T = r.tension_limit;
  o.start_x = r.slice.start.x();
  o.start_y = r.slice.start.y();
  const auto main = run_trace(r, o, "T=505", verify_threads(a));
  save(dir / "marionet-crane.json", main);
  const std::string rep = (dir / "marionet-crane.json").string();
  std::ostringstream notes;
  notes << verified("marionet-crane.json", main);
  paper_plot({rep, "-o", (dir / "fig1.png").string(), "--arcs", "first", "--no-regions", "--title",
                         "Fig. 1: arcs from the first extremal poses"});
  paper_plot({rep, "-o", (dir / "fig2.png").string(), "--no-regions", "--title", "Fig. 2: border after completion"});
  // Fig. 3 and 4 need a crossing of arcs on two IK sheets. At T = 505 N the certified trace has
  // none: the fold of the IK (where the main sheet meets the second one, the paper's singular
  // curve) passes next to the S4/S5 end-point with max(H4, H5) >= (508 N)^2 all along it, so it
  // stays just outside the workspace. The figures then come from the T = 520 N slice, where the
  // fold enters the workspace, and say so in their titles.
  auto crossing_figures = [&](const catena::workspace::Report& with, const std::string& path, const std::string& label) {
    const auto& c = with.crossings[0];
    std::ostringstream zoom;
    zoom << c.x - 0.4 << "," << c.x + 0.4 << "," << c.y - 0.4 << "," << c.y + 0.4;
    paper_plot({path, "-o", (dir / "fig3.png").string(), "--probes", "0", "--title",
                           "Fig. 3: H_j along x+, x-, y+, y- from the crossing M" + label});
    paper_plot({path, "-o", (dir / "fig4.png").string(), "--zoom=" + zoom.str(), "--title",
                           "Fig. 4: crossing and singular curve" + label});
  };
  if (!main.crossings.empty()) {
    crossing_figures(main, rep, "");
  } else {
    catena::workspace::TraceOptions o520 = o;
    o520.T = 520.0;
    const auto t520 = run_trace(r, o520, "T=520", verify_threads(a));
    save(dir / "marionet-crane-T520.json", t520);
    notes << verified("marionet-crane-T520.json", t520);
    notes << "fig3, fig4: the T = 505 N trace has no crossing of arcs on different IK sheets (S4 and S5 meet at an "
             "end-point; the fold of the IK stays outside the workspace)";
    if (t520.crossings.empty()) {
      notes << "; the T = 520 N trace has none either: not produced\n";
    } else {
      crossing_figures(t520, (dir / "marionet-crane-T520.json").string(), " (T = 520 N, not the paper's 505 N)");
      notes << "; drawn from the T = 520 N trace (marionet-crane-T520.json) instead\n";
    }
  }
  paper_plot({rep, "-o", (dir / "fig5.png").string(), "--title", "Fig. 5: regions per sheet of IK solutions"});
  // Fig. 6: the workspace for L0 <= 25 m (no tension limit in effect) against the one for T = 505 N.
  catena::workspace::TraceOptions o25 = o;
  o25.T = 1e5;
  o25.L_max = 25.0;
  // The W25 extremal searches stop on the IK fold: its certified continuation (37 x 37 augmented
  // system, about 3000 vertices) bounds the regions of both sheets there.
  const auto w25 = run_trace(r, o25, "L<=25", verify_threads(a));
  notes << "fig6: W25 traced with its singular curves (the IK fold bounds its regions)\n";
  notes << verified("marionet-crane-L25.json", w25);
  save(dir / "marionet-crane-L25.json", w25);
  paper_plot({(dir / "marionet-crane-L25.json").string(), "-o", (dir / "fig6.png").string(), "--compare", rep,
                         "--label-a", "W25 (L0 <= 25 m)", "--label-b", "T = 505 N", "--title", "Fig. 6: W25 against T = 505 N"});
  std::ostringstream table;
  table << "stage                               catena [s]   paper (Maple + ALIAS)\n";
  auto row = [&](const char* name, double s, const char* paper) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%-36s%10.3f   %s\n", name, s, paper);
    table << buf;
  };
  row("extremal poses from the start pose", main.timings.at("extremal"), "5 min");
  row("border arcs (continuation+completion)", main.timings.at("continuation") + main.timings.at("completion"), "15 min");
  row("crossings + singular arcs", main.timings.at("crossings") + main.timings.at("singular"), "30 min");
  row("regions", main.timings.at("regions"), "-");
  row("total", main.timings.at("total"), "50 min");
  table << "\n" << catena::app::cogiro_figures(dir, verify_threads(a));  // Fig. 7-9 (cmd_figures_cogiro.cpp)
  catena::app::write_file_atomically(dir / "timings.txt", table.str() + "\n" + notes.str());
  std::fputs((table.str() + notes.str()).c_str(), stdout);
  return 0;
}

const bool registered = catena::app::register_command(
    {"figures", "the paper's figures (MARIONET-CRANE Fig. 1-6, COGIRO Fig. 7-9) into out/figures/, every certified trace verified, and the time per stage",
     [](catena::app::Options& sub) -> std::function<int()> {
       auto a = std::make_shared<FigArgs>();
       sub.flag("--paper", a->paper, "Fig. 1 to 9 of the paper");
       sub.option("-o,--output", a->out, "folder").show_default();
       sub.option("--threads", a->threads, "threads of verify (0: every core; the traces run on one thread)")
           .non_negative();
       return [a] { return run_figures(*a); };
     }});

}  // namespace
