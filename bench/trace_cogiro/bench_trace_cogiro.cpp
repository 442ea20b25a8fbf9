// Time per stage of the certified COGIRO slice (paper IV-C: z = 2 m, T = 470 N, start (0, 0),
// R = I) for cogiro-calibrated.json, sagging with 1 and 2 threads and ideal cables, as ratios
// against the certified 1-thread run. (cogiro.json, Table II as printed, has its start pose
// outside the workspace: see the note printed at the end.)
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "catena/workspace/redundant.hpp"

int main() {
  using namespace catena;
  const std::string dir = std::string(CATENA_SOURCE_DIR) + "/robots/";
  const Robot r = load_robot(dir + "cogiro-calibrated.json");
  workspace::TraceOptions o;
  o.z = r.slice.z;
  o.T = r.tension_limit;
  o.start_x = r.slice.start.x();
  o.start_y = r.slice.start.y();
  struct Run {
    std::string name;
    workspace::Report rep;
  };
  // CATENA_BENCH_RUNS: a comma-separated subset of sagging1, sagging2, ideal (default: all three);
  // the first run given is the baseline of the ratios.
  const char* env = std::getenv("CATENA_BENCH_RUNS");
  const std::string which = env && *env ? std::string(",") + env + "," : ",sagging1,sagging2,ideal,";
  std::vector<Run> runs;
  std::size_t pos = 1;
  while (pos < which.size()) {
    const std::size_t end = which.find(',', pos);
    const std::string w = which.substr(pos, end - pos);
    pos = end + 1;
    if (w.empty()) continue;
    if (w != "sagging1" && w != "sagging2" && w != "ideal") {
      std::fprintf(stderr, "CATENA_BENCH_RUNS: unknown run '%s' (sagging1, sagging2, ideal)\n", w.c_str());
      return 2;
    }
    o.ideal = w == "ideal";
    o.threads = w == "sagging2" ? 2 : 1;
    runs.push_back({o.ideal ? "ideal, 1 thread" : "sagging, " + std::to_string(o.threads) + " thread(s)",
                    workspace::trace_redundant(r, o)});
  }
  if (runs.empty()) {
    std::fprintf(stderr, "CATENA_BENCH_RUNS: no run given (sagging1, sagging2, ideal)\n");
    return 2;
  }
  const std::vector<std::string> stages{"extremal", "continuation", "completion", "stationary", "regions", "total"};
  std::printf("COGIRO-calibrated, z = 2 m, T = 470 N\n%-24s", "stage [s]");
  for (const auto& s : stages) std::printf("%13s", s.c_str());
  std::printf("%6s%6s%10s%10s%13s%9s%8s\n", "arcs", "ends", "vertices", "ms/vert", "Kantorovich", "area", "ratio");
  const double base = runs[0].rep.timings.at("total");
  for (auto& run : runs) {
    std::printf("%-24s", run.name.c_str());
    for (const auto& s : stages) std::printf("%13.3f", run.rep.timings[s]);
    const long v = run.rep.counts["vertices"];
    std::printf("%6ld%6ld%10ld%10.3f%13ld%9.2f%8.2f\n", run.rep.counts["arcs"], run.rep.counts["end_points"], v,
                1e3 * run.rep.timings["total"] / double(v > 0 ? v : 1), run.rep.counts["kantorovich_tests"],
                run.rep.union_area, run.rep.timings["total"] / base);
  }
  std::printf("%-24s%13s%13s%13s%15s\n", "Kantorovich tests", "extremal", "continuation", "completion", "kkt split [s]");
  for (auto& run : runs)
    std::printf("%-24s%13ld%13ld%13ld%15.3f\n", run.name.c_str(), run.rep.counts["kantorovich_tests_extremal"],
                run.rep.counts["kantorovich_tests_continuation"], run.rep.counts["kantorovich_tests_completion"],
                run.rep.timings["kkt_split"]);
  std::printf("%-24s%10s%10s%10s%10s%10s%10s%10s%10s%10s\n", "stationary pieces", "pieces", "2 cables", "1 cable",
              "vertices", "proven", "events", "proven", "splits", "unlinked");
  for (auto& run : runs)
    std::printf("%-24s%10ld%10ld%10ld%10ld%10ld%10ld%10ld%10ld%10ld\n", run.name.c_str(),
                run.rep.counts["stationary_pieces"], run.rep.counts["stationary_pieces_2"],
                run.rep.counts["stationary_pieces_1"], run.rep.counts["stationary_vertices"],
                run.rep.counts["stationary_certified_vertices"], run.rep.counts["stationary_event_vertices"],
                run.rep.counts["stationary_event_certified"], run.rep.counts["stationary_split_points"],
                run.rep.counts["stationary_unlinked"]);
  std::printf("%-24s%13s%13s%13s\n", "regions", "faces", "by witness", "by Ipopt");
  for (auto& run : runs)
    std::printf("%-24s%13ld%13ld%13ld\n", run.name.c_str(), run.rep.counts["faces"],
                run.rep.counts["faces_inside_by_witness"], run.rep.counts["margin_evaluations"]);
  // CATENA_BENCH_JSON=path: the first run's report, to look at (catena figures / plots).
  if (const char* out = std::getenv("CATENA_BENCH_JSON")) {
    if (std::FILE* f = std::fopen(out, "w")) {
      const std::string text = workspace::to_json_text(runs[0].rep);
      std::fwrite(text.data(), 1, text.size(), f);
      std::fclose(f);
    }
  }
  if (which.find(",sagging1,") == std::string::npos) return 0;
  try {
    o.ideal = false;
    workspace::trace_redundant(load_robot(dir + "cogiro.json"), o);
  } catch (const std::invalid_argument& e) {
    std::printf("cogiro.json (Table II as printed): %s\n", e.what());
  }
  std::printf("paper (Maple + ALIAS): 50 minutes for the whole computation\n");
  return 0;
}
