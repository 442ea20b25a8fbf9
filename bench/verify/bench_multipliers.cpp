// bench_multipliers: the stationarity system of the min-max multipliers along a COGIRO arc
// (verify/multipliers.hpp), assembled cable by cable (linear) against the whole KKT family in
// Dual<I, 24> (linear_generic, the baseline), and the Krawczyk solve that follows, over a box of
// radius 1e-4 around the argmin of the tension margin on the border at y = 0 (calibrated
// geometry, T = 470 N, z = 2 m). Printed as ratios against the baseline, in this process.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "catena/robots/redundant.hpp"
#include "catena/verify/multipliers.hpp"

int main() {
  using namespace catena;
  using clock = std::chrono::steady_clock;
  constexpr double kT = 470.0, kZ = 2.0;
  const CdprModel m(load_robot(std::string(CATENA_ROBOTS_DIR) + "/cogiro-calibrated.json"));
  // The border on y = 0 between x = 5.5 and 6 m (bisection of margin - T).
  double lo = 5.5, hi = 6.0;
  TensionMargin t;
  for (int it = 0; it < 30; ++it) {
    const double mid = 0.5 * (lo + hi);
    TensionMarginOptions o;
    if (!t.q.empty()) o.q0 = t.q;
    const TensionMargin tm = tension_margin(m, Eigen::Vector3d(mid, 0.0, kZ), o);
    if (!tm.ok) break;
    t = tm;
    (tm.margin < kT ? lo : hi) = mid;
  }
  if (t.active.size() != 3) {
    std::fprintf(stderr, "bench_multipliers: no border point with three active cables (%zu)\n", t.active.size());
    return 1;
  }
  // The three tensions at T, v_j = H_j / T^2 - 1, stationarity rows scaled by T.
  auto at_T = [&](int j) { return Limit{LimitKind::tension_b, t.active[j], kT}; };
  const KktFamily<8, 3> fam{&m, {at_T(0), at_T(1), at_T(2)}, {1.0, 1.0, 1.0}, kZ, kT};
  using AM = verify::detail::ArcMultipliers<Interval, 8>;
  const AM am{fam};
  std::array<Interval, 26> u;
  for (int i = 0; i < 24; ++i) u[i] = Interval(t.q[i] - 1e-4 * std::max(1.0, std::fabs(t.q[i])), t.q[i] + 1e-4 * std::max(1.0, std::fabs(t.q[i])));
  u[24] = Interval(lo - 1e-4, lo + 1e-4);
  u[25] = Interval(-1e-4, 1e-4);

  const int reps = 200;
  double sink = 0.0;  // keeps the calls
  auto time = [&](auto&& f) {
    const auto t0 = clock::now();
    for (int r = 0; r < reps; ++r) sink += f();
    return std::chrono::duration<double>(clock::now() - t0).count() / reps;
  };
  const double generic = time([&] { return am.linear_generic(u.data()).A[0][0].upper(); });
  const double fast = time([&] { return am.linear(u.data()).A[0][0].upper(); });
  const AM::Linear L = am.linear(u.data());
  const double solve = time([&] {
    IntervalLinear<Interval, AM::C> sol(L.A);
    const auto x = sol.solve(L.b);
    return x ? (*x)[0].upper() : 0.0;
  });
  std::printf("border point (%.4f, 0), active cables %d %d %d, box radius 1e-4\n", lo, t.active[0] + 1,
              t.active[1] + 1, t.active[2] + 1);
  std::printf("%-44s %12s %8s\n", "run", "us/call", "ratio");
  std::printf("%-44s %12.1f %8.2f\n", "A, b: whole family in Dual<I, 24> (baseline)", 1e6 * generic, 1.0);
  std::printf("%-44s %12.1f %8.2f\n", "A, b: cable by cable in Dual<I, 3>", 1e6 * fast, generic / fast);
  std::printf("%-44s %12.1f %8.2f\n", "Krawczyk solve of the 24 x 24 system", 1e6 * solve, generic / solve);
  return sink == 12345.678 ? 2 : 0;
}
