// catena compare A.json B.json [-o diff.json] [--plot diff.png]: arcs matched by branch and
// leading constraints, their Hausdorff distances, what one report has and the other lacks, areas
// and counts (verify/compare.hpp); the overlay plot by scripts/plot_compare.py.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>

#include "catena/report/report.hpp"
#include "catena/verify/compare.hpp"
#include "catena/verify/json.hpp"
#include "command.hpp"
#include "common.hpp"
#include "output.hpp"

namespace {

using catena::app::InputError;
namespace fs = std::filesystem;

struct CompareArgs {
  std::string a, b, output, plot;
};


std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

int run_compare(const CompareArgs& a) {
  const std::string ext = fs::path(a.plot).extension().string();
  if (!a.plot.empty() && ext != ".png" && ext != ".svg" && ext != ".pdf")
    throw InputError("--plot must end in .png, .svg or .pdf");
  const auto A = catena::app::read_report(a.a), B = catena::app::read_report(a.b);
  std::optional<catena::app::OutputFile> out, plot;
  if (!a.output.empty()) out.emplace(a.output);
  if (!a.plot.empty()) plot.emplace(a.plot);
  const catena::verify::Comparison c = catena::verify::compare_reports(A, B);
  nlohmann::json j = catena::verify::to_json(c);
  j["a"] = a.a;
  j["b"] = a.b;
  if (out) catena::app::commit({{&*out, j.dump(1) + "\n"}});
  std::printf("%-40s %6s %6s %12s\n", "arc (branch, leading)", "A", "B", "Hausdorff [m]");
  for (const auto& m : c.matched)
    std::printf("%-40s %6d %6d %12.3g\n", m.key.c_str(), m.arc_a, m.arc_b, m.hausdorff);
  for (const auto& [k, id] : c.only_a) std::printf("%-40s %6d %6s %12s\n", k.c_str(), id, "-", "only in A");
  for (const auto& [k, id] : c.only_b) std::printf("%-40s %6s %6d %12s\n", k.c_str(), "-", id, "only in B");
  std::printf("union area: A %.6g m^2, B %.6g m^2, difference %.3g m^2\n", c.area_a, c.area_b, c.area_b - c.area_a);
  for (const auto& [n, x, y] : c.counts) std::printf("%-16s A %8ld  B %8ld\n", n.c_str(), x, y);
  if (plot) {
    const fs::path script = fs::path(CATENA_ROBOTS_DIR).parent_path() / "scripts" / "plot_compare.py";
    const std::string cmd = "/usr/bin/python3 " + quote(script.string()) + " " + quote(a.a) + " " + quote(a.b) + " " +
                            quote(plot->temporary().string());
    if (std::system(cmd.c_str()) != 0) throw InputError("the plot script failed (" + script.string() + ")");
    catena::app::commit({{&*plot, std::nullopt}});
  }
  return 0;
}

const bool registered = catena::app::register_command({
    "compare", "compare two workspace reports: matched arcs, Hausdorff distances, areas, counts",
    [](catena::app::Options& sub) -> std::function<int()> {
      auto a = std::make_shared<CompareArgs>();
      sub.option("A", a->a, "first report").required();
      sub.option("B", a->b, "second report").required();
      sub.option("-o,--output", a->output, "diff.json (written atomically)");
      sub.option("--plot", a->plot, "overlay plot (.png, .svg or .pdf; matplotlib via /usr/bin/python3)");
      return [a] { return run_compare(*a); };
    }});

}  // namespace
