// catena plot report.json -o fig.png|svg|pdf: draws a report with scripts/plot_report.py.
#include <cstdlib>
#include <filesystem>

#include "catena/report/report.hpp"
#include "catena/robots/request.hpp"
#include "command.hpp"
#include "common.hpp"
#include "output.hpp"

namespace catena::app {

namespace fs = std::filesystem;

fs::path resolve_robot(const std::string& arg) {
  try {
    return catena::resolve_robot(arg, CATENA_ROBOTS_DIR);
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
}

fs::path plot_script() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec)
    for (fs::path d = exe.parent_path(); !d.empty() && d != d.parent_path(); d = d.parent_path())
      if (fs::exists(d / "scripts" / "plot_report.py")) return d / "scripts" / "plot_report.py";
#ifdef CATENA_ROBOTS_DIR
  const fs::path s = fs::path(CATENA_ROBOTS_DIR).parent_path() / "scripts" / "plot_report.py";
  if (fs::exists(s)) return s;
#endif
  throw InputError("cannot find scripts/plot_report.py");
}

static std::string quote(const std::string& s) {
  std::string r = "'";
  for (char c : s) r += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return r + "'";
}

void run_plot(const std::vector<std::string>& args) {
  const std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  std::string cmd = python + " " + quote(plot_script().string());
  // Two appends: " " + quote(a) here draws a false -Wrestrict from GCC 12 once inlined.
  for (const std::string& a : args) {
    cmd += ' ';
    cmd += quote(a);
  }
  if (std::system(cmd.c_str()) != 0) throw InputError("the plot script failed: " + cmd);
}

}  // namespace catena::app

namespace {

namespace fs = std::filesystem;
using catena::app::InputError;

struct PlotArgs {
  std::string report, output, title, compare, zoom, paving;
  bool no_regions = false;
  int probes = -1;  // Fig. 3: the probes of this crossing
};

int run_plot_command(const PlotArgs& a) {
  const catena::workspace::Report rep = catena::app::read_report(a.report);
  if (a.probes >= 0 && a.probes >= int(rep.crossings.size()))
    throw InputError("--probes " + std::to_string(a.probes) + ": " + a.report + " has " +
                     std::to_string(rep.crossings.size()) + " crossing(s)");
  const std::string ext = fs::path(a.output).extension().string();
  if (ext != ".png" && ext != ".svg" && ext != ".pdf") throw InputError("-o must end in .png, .svg or .pdf");
  // The script draws into the temporary, which is renamed only if it succeeds.
  catena::app::OutputFile out(a.output);
  std::vector<std::string> args{a.report, "-o", out.temporary().string()};
  if (!a.title.empty()) args.insert(args.end(), {"--title", a.title});
  if (!a.compare.empty()) args.insert(args.end(), {"--compare", a.compare});
  if (!a.zoom.empty()) args.push_back("--zoom=" + a.zoom);  // "=" keeps a negative first bound from reading as an option
  if (a.no_regions) args.push_back("--no-regions");
  if (!a.paving.empty()) {
    const catena::workspace::Paving p = catena::app::read_paving(a.paving);
    const auto& s = rep.slice;
    if (p.robot != rep.robot || p.slice.z != s.z || p.slice.T != s.T || p.slice.orientation != s.orientation ||
        p.slice.model != s.model)
      throw InputError("--paving " + a.paving + ": a paving of another slice than " + a.report + "'s");
    args.insert(args.end(), {"--paving", a.paving});
  }
  if (a.probes >= 0) args.insert(args.end(), {"--probes", std::to_string(a.probes)});
  catena::app::run_plot(args);
  catena::app::commit({{&out, std::nullopt}});
  catena::app::progress("plot", out.path().string());
  return 0;
}

const bool registered = catena::app::register_command(
    {"plot", "draw a workspace report (PNG, SVG or PDF) with scripts/plot_report.py",
     [](catena::app::Options& sub) -> std::function<int()> {
       auto a = std::make_shared<PlotArgs>();
       sub.option("report", a->report, "report written by catena trace").required();
       sub.option("-o,--output", a->output, "figure: .png, .svg or .pdf").required();
       sub.option("--title", a->title, "title");
       sub.option("--compare", a->compare, "a second report drawn over the first");
       sub.option("--zoom", a->zoom, "xmin,xmax,ymin,ymax");
       sub.flag("--no-regions", a->no_regions, "arcs only");
       sub.option("--probes", a->probes, "Fig. 3: H_j along the axes from crossing K");
       sub.option("--paving", a->paving, "a paving of the same slice (catena pave): its cells under the arcs");
       return [a] { return run_plot_command(*a); };
     }});

}  // namespace
