// IK solves per second at random poses of the MARIONET-CRANE slice (z = 2 m): from a
// neighbouring solution (the tracer's case: 1 cm away) and from scratch (ideal-cable start).
// Baseline: the from-scratch solve, run in the same process.
#include <chrono>
#include <cstdio>
#include <random>
#include <vector>

#include "catena/robots/ik.hpp"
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
  return 0;
}
