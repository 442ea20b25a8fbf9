// IK solves per second at random poses of the MARIONET-CRANE slice (z = 2 m): from a
// neighbouring solution (the tracer's case: 1 cm away) and from scratch (ideal-cable start).
// Baseline: the from-scratch solve, run in the same process.
// COGIRO (8 cables, calibrated geometry, z = 2 m): tension-margin solves (Ipopt min-max over the
// IK variety) from scratch and warm-started from a neighbour's argmin, and Newton on the square
// IK with a pair of fixed unstrained lengths (IkFixedSystem<8, 2>), 1 cm from a known solution.
#include <chrono>
#include <cstdio>
#include <random>
#include <vector>

#include "catena/robots/ik.hpp"
#include "catena/robots/ideal.hpp"
#include "catena/robots/redundant.hpp"
#include "catena/robots/systems.hpp"
#include "catena/solvers/kinsol.hpp"
#include "catena/solvers/newton.hpp"

namespace {

using namespace catena;
using Clock = std::chrono::steady_clock;

template <class F>
double per_second(int count, F&& f) {
  const auto t0 = Clock::now();
  int done = 0;
  for (int k = 0; k < count; ++k) done += f(k);
  const double s = std::chrono::duration<double>(Clock::now() - t0).count();
  (void)done;
  return count / s;
}

}  // namespace

int main() {
  const CdprModel m(load_robot(CATENA_ROBOTS_DIR "/marionet-crane.json"));
  // Poses of the slice that have a solution, each with a neighbour 1 cm away.
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> ux(1.0, 3.5), uy(5.0, 11.0), ua(0.0, 2 * M_PI);
  std::vector<Eigen::Vector3d> poses, near;
  std::vector<std::vector<double>> sols;
  while (poses.size() < 200) {
    const Eigen::Vector3d C(ux(rng), uy(rng), 2.0);
    try {
      const IkSolution s = solve_ik(m, C);
      const double a = ua(rng);
      poses.push_back(C);
      near.push_back(C + 0.01 * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0));
      sols.push_back(s.q);
    } catch (const PoseOutsideWorkspace&) {
    }
  }
  const int n = int(poses.size());
  const int reps = 5;
  const double scratch = per_second(reps * n, [&](int k) {
    return int(solve_ik(m, poses[k % n]).residual < 1e-9);
  });
  const double neighbour = per_second(reps * n, [&](int k) {
    return int(solve_ik_from(m, near[k % n], sols[k % n]).residual < 1e-9);
  });
  // The bare Newton iteration from the neighbour, without the report (the tracer's inner loop).
  const double bare = per_second(reps * n, [&](int k) {
    IkSystem<6> s(m, near[k % n]);
    std::array<double, 18> x;
    std::copy(sols[k % n].begin(), sols[k % n].end(), x.begin());
    return int(newton(s, x).converged);
  });
  const double kinsol = per_second(reps * n, [&](int k) {
    IkSystem<6> s(m, near[k % n]);
    std::array<double, 18> x;
    std::copy(sols[k % n].begin(), sols[k % n].end(), x.begin());
    return int(kinsol_solve(s, x).converged);
  });
  std::printf("IK solves per second, MARIONET-CRANE slice z = 2 m, %d poses x %d\n", n, reps);
  std::printf("%-44s %14s %8s\n", "case", "solves/s", "ratio");
  std::printf("%-44s %14.0f %8.2f\n", "from scratch (ideal start + Newton) [base]", scratch, 1.0);
  std::printf("%-44s %14.0f %8.2f\n", "from a neighbouring solution (solve_ik_from)", neighbour,
              neighbour / scratch);
  std::printf("%-44s %14.0f %8.2f\n", "bare Newton from the neighbour", bare, bare / scratch);
  std::printf("%-44s %14.0f %8.2f\n", "KINSOL line search from the neighbour", kinsol, kinsol / scratch);

  // ---- 8 cables ----------------------------------------------------------------------------
  const CdprModel c(load_robot(CATENA_ROBOTS_DIR "/cogiro-calibrated.json"));
  std::uniform_real_distribution<double> cx(-4.0, 4.0), cy(-3.0, 3.0);
  std::vector<Eigen::Vector3d> cp, cn;
  std::vector<std::vector<double>> cq;
  while (cp.size() < 40) {
    const Eigen::Vector3d C(cx(rng), cy(rng), 2.0);
    const TensionMargin t = tension_margin(c, C);
    if (!t.ok) continue;
    const double a = ua(rng);
    cp.push_back(C);
    cn.push_back(C + 0.01 * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0));
    cq.push_back(t.q);
  }
  const int nc = int(cp.size());
  const double margin = per_second(nc, [&](int k) { return int(tension_margin(c, cp[k]).ok); });
  const double warm = per_second(nc, [&](int k) {
    TensionMarginOptions o;
    o.q0 = cq[k];
    return int(tension_margin(c, cn[k], o).ok);
  });
  const double ideal = per_second(reps * nc, [&](int k) { return int(ideal_margin(c, cp[k % nc]).ok); });
  // Newton on the square IK with L0 of cables 1 and 2 (one of each layer) fixed.
  const double fixed = per_second(reps * nc, [&](int k) {
    const std::vector<double>& q = cq[k % nc];
    const IkFixedSystem<8, 2> s(c, cn[k % nc], {0, 1}, {q[2], q[5]});
    std::array<double, 24> qa;
    std::copy(q.begin(), q.end(), qa.begin());
    auto x = s.reduce(qa);
    return int(newton(s, x).converged);
  });
  std::printf("\nCOGIRO (calibrated), slice z = 2 m, %d poses; ratios against the tension margin from scratch\n", nc);
  std::printf("%-44s %14s %8s\n", "case", "solves/s", "ratio");
  std::printf("%-44s %14.1f %8.2f\n", "tension margin from scratch (Ipopt) [base]", margin, 1.0);
  std::printf("%-44s %14.1f %8.2f\n", "tension margin from a neighbour's argmin", warm, warm / margin);
  std::printf("%-44s %14.1f %8.2f\n", "ideal-cable LP margin (Ipopt LP)", ideal, ideal / margin);
  std::printf("%-44s %14.1f %8.2f\n", "fixed-L0 Newton (IkFixedSystem<8,2>), 1 cm", fixed, fixed / margin);
  return 0;
}
