// Time per stage and per vertex of the MARIONET-CRANE slice (z = 2 m, start (2, 8)): the paper's
// T = 505 N slice certified with 1 and 2 threads and --float, and the T = 520 N slice, where the IK
// fold enters the workspace (a singular curve, a crossing of S4 and S5, two sheets), certified with
// 1 and 2 threads. Ratios against the certified 505 N, 1-thread run of the same process.
// CATENA_BENCH_REPEAT=k runs each configuration k times and keeps the fastest (the machine is shared).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "catena/workspace/tracer.hpp"

int main() {
  using namespace catena;
  const Robot r = load_robot(std::string(CATENA_SOURCE_DIR) + "/robots/marionet-crane.json");
  const int repeat = std::getenv("CATENA_BENCH_REPEAT") ? std::max(1, std::atoi(std::getenv("CATENA_BENCH_REPEAT"))) : 1;
  workspace::TraceOptions base;
  base.z = r.slice.z;
  base.T = r.tension_limit;
  base.start_x = r.slice.start.x();
  base.start_y = r.slice.start.y();
  struct Config {
    std::string name;
    workspace::TraceOptions o;
  };
  std::vector<Config> configs;
  for (int threads : {1, 2}) {
    workspace::TraceOptions o = base;
    o.threads = threads;
    configs.push_back({"505 N certified, " + std::to_string(threads) + " thr", o});
  }
  {
    workspace::TraceOptions o = base;
    o.certified = false;
    o.step = 0.05;
    configs.push_back({"505 N --float, step 0.05", o});
  }
  for (int threads : {1, 2}) {
    workspace::TraceOptions o = base;
    o.T = 520.0;
    o.threads = threads;
    configs.push_back({"520 N certified, " + std::to_string(threads) + " thr", o});
  }
  struct Run {
    std::string name;
    workspace::Report rep;
  };
  std::vector<Run> runs;
  for (const Config& c : configs) {
    Run best{c.name, {}};
    for (int k = 0; k < repeat; ++k) {
      workspace::Report rep = workspace::trace(r, c.o);
      if (k == 0 || rep.timings.at("total") < best.rep.timings.at("total")) best.rep = std::move(rep);
    }
    runs.push_back(std::move(best));
  }
  const std::vector<std::string> stages{"extremal", "continuation", "completion", "crossings", "singular", "regions", "total"};
  std::printf("%-27s", "stage [s]");
  for (const auto& s : stages) std::printf("%13s", s.c_str());
  std::printf("%9s%10s%12s%11s%8s%7s\n", "vertices", "singular", "ms/vertex", "Kantorov.", "area", "ratio");
  const double t0 = runs[0].rep.timings.at("total");
  for (auto& run : runs) {
    std::printf("%-27s", run.name.c_str());
    for (const auto& s : stages) std::printf("%13.3f", run.rep.timings[s]);
    const long v = run.rep.counts["vertices"];
    long vs = 0;
    for (const auto& a : run.rep.arcs)
      if (a.kind == catena::workspace::ConstraintKind::singular) vs += long(a.vertices.size());
    std::printf("%9ld%10ld%12.3f%11ld%8.3f%7.2f\n", v, vs, 1e3 * run.rep.timings["total"] / double(v),
                run.rep.counts["kantorovich_tests"], run.rep.union_area, run.rep.timings["total"] / t0);
  }
  std::printf("paper (Maple + ALIAS): extremal 300 s, border arcs 900 s, singular arcs 1800 s\n");
  return 0;
}
