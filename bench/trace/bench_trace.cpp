// Time per stage and per vertex of the MARIONET-CRANE slice (z = 2 m, T = 505 N, start (2, 8)):
// certified with 1 and 2 threads, and --float, as ratios against the certified 1-thread run.
#include <cstdio>
#include <string>
#include <vector>

#include "catena/workspace/tracer.hpp"

int main() {
  using namespace catena;
  const Robot r = load_robot(std::string(CATENA_SOURCE_DIR) + "/robots/marionet-crane.json");
  workspace::TraceOptions o;
  o.z = r.slice.z;
  o.T = r.tension_limit;
  o.start_x = r.slice.start.x();
  o.start_y = r.slice.start.y();
  struct Run {
    std::string name;
    workspace::Report rep;
  };
  std::vector<Run> runs;
  for (int threads : {1, 2}) {
    o.threads = threads;
    runs.push_back({"certified, " + std::to_string(threads) + " thread(s)", workspace::trace(r, o)});
  }
  o.threads = 1;
  o.certified = false;
  o.step = 0.05;
  runs.push_back({"--float, step 0.05 m", workspace::trace(r, o)});
  const std::vector<std::string> stages{"extremal", "continuation", "completion", "crossings", "singular", "regions", "total"};
  std::printf("%-28s", "stage [s]");
  for (const auto& s : stages) std::printf("%13s", s.c_str());
  std::printf("%10s%12s%14s%10s\n", "vertices", "ms/vertex", "Kantorovich", "ratio");
  const double base = runs[0].rep.timings.at("total");
  for (auto& run : runs) {
    std::printf("%-28s", run.name.c_str());
    for (const auto& s : stages) std::printf("%13.3f", run.rep.timings[s]);
    const long v = run.rep.counts["vertices"];
    std::printf("%10ld%12.3f%14ld%10.2f\n", v, 1e3 * run.rep.timings["total"] / double(v), run.rep.counts["kantorovich_tests"],
                run.rep.timings["total"] / base);
  }
  std::printf("paper (Maple + ALIAS): extremal 300 s, border arcs 900 s, singular arcs 1800 s\n");
  return 0;
}
