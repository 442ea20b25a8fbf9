// bench_verify [report.json] [--mpfr]: items verified per second, 1 and 2 threads, in double
// intervals (and at 113 bits with --mpfr), as ratios against the 1-thread double run.
// Without a report it traces MARIONET-CRANE at z = 2 m (certified) first.
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "catena/verify/verify.hpp"
#include "catena/workspace/tracer.hpp"

int main(int argc, char** argv) {
  using namespace catena;
  using clock = std::chrono::steady_clock;
  bool mpfr = false;
  std::string path;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--mpfr")) mpfr = true;
    else path = argv[i];
  }
  workspace::Report rep;
  if (!path.empty()) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    rep = workspace::report_from_json_text(ss.str());
  } else {
    const Robot robot = load_robot(std::string(CATENA_ROBOTS_DIR) + "/marionet-crane.json");
    workspace::TraceOptions o;
    o.z = 2.0;
    o.T = 505.0;
    o.start_x = 2.0;
    o.start_y = 8.0;
    rep = workspace::trace(robot, o);
  }
  long vertices = 0;
  for (const auto& a : rep.arcs) vertices += long(a.vertices.size());
  std::printf("report: %zu arcs, %ld vertices, %zu end-points, %zu crossings, %zu singular points\n", rep.arcs.size(),
              vertices, rep.end_points.size(), rep.crossings.size(), rep.singular_points.size());
  std::printf("%-28s %8s %10s %12s %12s %8s %s\n", "run", "threads", "seconds", "items/s", "vertices/s", "ratio",
              "certified");
  double base = 0.0;
  auto bench = [&](const char* name, int precision, int threads, bool pieces) {
    verify::VerifyOptions o;
    o.precision = precision;
    o.threads = threads;
    o.pieces = pieces;
    // A report traced here is the tracer's own pass: its pieces state no Hausdorff bound yet
    // (catena trace states the proven ones), so they are not refused for it.
    o.state_hausdorff = path.empty();
    const auto t0 = clock::now();
    const verify::VerificationResult r = verify::verify_report(rep, o);
    const double s = std::chrono::duration<double>(clock::now() - t0).count();
    const double rate = double(r.items.size()) / s;
    if (base == 0.0) base = s;
    std::printf("%-28s %8d %10.3f %12.0f %12.0f %8.2f %d/%zu\n", name, threads, s, rate, double(vertices) / s, base / s,
                r.certified, r.items.size());
  };
  bench("double, points + pieces", 53, 1, true);
  bench("double, points + pieces", 53, 2, true);
  bench("double, points only", 53, 1, false);
  bench("double, points only", 53, 2, false);
  if (mpfr) {
    bench("mpfr 113, points + pieces", 113, 1, true);
    bench("mpfr 113, points + pieces", 113, 2, true);
  }
  return 0;
}
