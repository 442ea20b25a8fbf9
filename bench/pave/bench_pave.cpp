// The paving of the MARIONET-CRANE default slice (z = 2 m, T = 505 N): cells by kind, time per
// stage, with 1 and 2 threads, and verify of the paving. Ratios against the 1-thread paving of the
// same process. CATENA_BENCH_MIN_CELL sets the minimal cell (default 0.01 m, the command's);
// CATENA_BENCH_REPEAT=k keeps the fastest of k runs (the machine is shared).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "catena/pave/pave.hpp"
#include "catena/pave/undecided_reach.hpp"
#include "catena/verify/paving.hpp"
#include "catena/workspace/trace_request.hpp"
#include "catena/workspace/tracer.hpp"

int main() {
  using namespace catena;
  const Robot r = load_robot(std::string(CATENA_SOURCE_DIR) + "/robots/marionet-crane.json");
  const workspace::TraceOptions slice = workspace::trace_options(r, {});
  const int repeat = std::getenv("CATENA_BENCH_REPEAT") ? std::max(1, std::atoi(std::getenv("CATENA_BENCH_REPEAT"))) : 1;
  pave::PavingOptions po;
  if (const char* m = std::getenv("CATENA_BENCH_MIN_CELL")) po.min_cell = std::atof(m);
  double base = 0.0;
  workspace::Paving last;
  std::printf("MARIONET-CRANE z = 2 m, T = 505 N, min cell %g m\n", po.min_cell);
  std::printf("%-10s %8s %8s %8s %8s %10s %10s %10s %8s %8s\n", "run", "cells", "inside", "outside", "undec.",
              "A_in m2", "A_out m2", "A_und m2", "seeds s", "total s");
  for (int threads : {1, 2}) {
    po.threads = threads;
    workspace::Paving best;
    for (int k = 0; k < repeat; ++k) {
      workspace::Paving p = pave::pave(r, slice, po);
      if (k == 0 || p.timings.at("total") < best.timings.at("total")) best = std::move(p);
    }
    const double t = best.timings.at("total");
    if (threads == 1) base = t;
    std::printf("%d thread%s  %8ld %8ld %8ld %8ld %10.4f %10.4f %10.4f %8.3f %8.2f  (%.2fx)\n", threads,
                threads > 1 ? "s" : " ", best.counts.at("cells"), best.counts.at("cells_inside"),
                best.counts.at("cells_outside"), best.counts.at("cells_undecided"), best.inside_area, best.outside_area,
                best.undecided_area, best.timings.at("seeds"), t, base / t);
    std::printf("           cells' time summed over threads: outside tests %.2f s, inside tests and the rest %.2f s\n",
                best.timings.at("outside_tests"), best.timings.at("inside_tests"));
    last = std::move(best);
  }
  // What is left to prove: the undecided cells against the traced border.
  const workspace::Report report = workspace::trace(r, slice);
  for (double within : {0.01, 0.1}) {
    const pave::UndecidedReach u = pave::undecided_reach(last, report.arcs, within);
    std::printf("undecided cells: up to %.3f m from the traced arcs; %.4f m^2 farther than %g m\n", u.reach,
                u.area_beyond, within);
  }
  for (int threads : {1, 2}) {
    verify::VerifyOptions vo;
    vo.robot = &r;
    vo.threads = threads;
    const auto t0 = std::chrono::steady_clock::now();
    const verify::PavingVerification v = verify::verify_paving(last, vo);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("verify, %d thread%s: %ld inside and %ld outside proven, %zu refused, %.2f s (%.2fx the 1-thread paving's time)\n",
                threads, threads > 1 ? "s" : "", v.inside, v.outside, v.refused.size(), s, s / base);
  }
}
