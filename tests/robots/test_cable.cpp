// One cable: the closed form against an independent integration of the catenary ODE (CVODES),
// the dual Jacobian against model.md's partial derivatives, the small-w limit, eq. (4).
#include <gtest/gtest.h>

#include <cvodes/cvodes.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <cmath>
#include <random>

#include "catena/robots/cable.hpp"

namespace {

using catena::CableEnd;
using catena::Dual;
using catena::Interval;

struct Params {
  double Fx, Fz, L0, EA0, w;
};

// dx/ds = H/EA0 + H/T, dz/ds = V/EA0 + V/T, V(s) = Fz - w (L0 - s), T = sqrt(H^2 + V^2).
int rhs(double s, N_Vector y, N_Vector dy, void* data) {
  const Params& p = *static_cast<const Params*>(data);
  const double V = p.Fz - p.w * (p.L0 - s);
  const double T = std::hypot(p.Fx, V);
  double* d = N_VGetArrayPointer(dy);
  d[0] = p.Fx / p.EA0 + p.Fx / T;
  d[1] = V / p.EA0 + V / T;
  (void)y;
  return 0;
}

// Integrates from A (s = 0) to s_end; returns (x, z).
std::array<double, 2> integrate(Params p, double s_end) {
  SUNContext ctx;
  SUNContext_Create(nullptr, &ctx);
  N_Vector y = N_VNew_Serial(2, ctx);
  N_VConst(0.0, y);
  void* mem = CVodeCreate(CV_ADAMS, ctx);
  CVodeInit(mem, rhs, 0.0, y);
  CVodeSStolerances(mem, 1e-13, 1e-13 * std::max(1.0, p.L0));
  CVodeSetUserData(mem, &p);
  CVodeSetMaxNumSteps(mem, 1000000);
  SUNNonlinearSolver nls = SUNNonlinSol_FixedPoint(y, 0, ctx);
  CVodeSetNonlinearSolver(mem, nls);
  double t = 0.0;
  const int flag = CVode(mem, s_end, y, &t, CV_NORMAL);
  EXPECT_GE(flag, 0);
  const std::array<double, 2> r = {NV_Ith_S(y, 0), NV_Ith_S(y, 1)};
  SUNNonlinSolFree(nls);
  CVodeFree(&mem);
  N_VDestroy(y);
  SUNContext_Free(&ctx);
  return r;
}

TEST(Cable, ClosedFormMatchesTheIntegratedOde) {
  std::mt19937_64 rng(20180101);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  int checked = 0, positive_fz = 0, negative_fz = 0, crossing = 0;
  for (int k = 0; k < 60; ++k) {
    Params p;
    p.Fx = std::exp(std::log(1.0) + u01(rng) * std::log(2000.0));   // 1 N .. 2 kN
    p.Fz = (u01(rng) * 2.0 - 1.0) * 1500.0;
    // Short (0.05 m) to very long (2 km) cables.
    p.L0 = k % 3 == 2 ? 200.0 + 1800.0 * u01(rng) : 0.05 + 30.0 * u01(rng);
    p.EA0 = std::exp(std::log(1e3) + u01(rng) * std::log(1e6));     // 1 kN .. 1 GN
    p.w = std::exp(std::log(0.01) + u01(rng) * std::log(1000.0));   // 0.01 .. 10 N/m
    const CableEnd<double> e = catena::irvine_end(p.Fx, p.Fz, p.L0, p.EA0, p.w);
    const auto ode = integrate(p, p.L0);
    const double scale = std::hypot(e.x, e.z);
    EXPECT_NEAR(e.x, ode[0], 1e-9 * scale) << "Fx " << p.Fx << " Fz " << p.Fz << " L0 " << p.L0;
    EXPECT_NEAR(e.z, ode[1], 1e-9 * scale) << "Fx " << p.Fx << " Fz " << p.Fz << " L0 " << p.L0;
    ++checked;
    const double Fb = p.Fz - p.w * p.L0;
    if (p.Fz > 0) ++positive_fz;
    if (p.Fz < 0) ++negative_fz;
    if (p.Fz > 0 && Fb < 0) ++crossing;
  }
  // Both branches of the asinh identity were exercised.
  EXPECT_GT(positive_fz, 5);
  EXPECT_GT(negative_fz, 5);
  EXPECT_GT(crossing, 3);
  EXPECT_EQ(checked, 60);
}

// The lowest point of eq. (4) against the ODE sampled at s* and at the ends.
TEST(Cable, LowestAltitudeMatchesTheOde) {
  const Params p{150.0, 40.0, 30.0, 5e4, 7.0};  // 0 < Fz < w L0: the lowest point is inside
  const double s_star = p.L0 - p.Fz / p.w;
  const double z_star = integrate(p, s_star)[1];
  const double low = catena::lowest_altitude(p.Fx, p.Fz, p.L0, p.EA0, p.w);
  EXPECT_NEAR(low, z_star, 1e-9 * std::fabs(z_star));
  // It is below both ends and below points around s*.
  EXPECT_LT(low, 0.0);
  EXPECT_LT(low, catena::irvine_end(p.Fx, p.Fz, p.L0, p.EA0, p.w).z);
  EXPECT_LT(low, integrate(p, s_star - 0.5)[1]);
  EXPECT_LT(low, integrate(p, s_star + 0.5)[1]);
  // Fz <= 0: B is the lowest point.
  const CableEnd<double> e = catena::irvine_end(150.0, -40.0, 30.0, 5e4, 7.0);
  EXPECT_EQ(catena::lowest_altitude(150.0, -40.0, 30.0, 5e4, 7.0), e.z);
  // Fz >= w L0: the cable rises from A.
  EXPECT_EQ(catena::lowest_altitude(150.0, 400.0, 30.0, 5e4, 7.0), 0.0);
}

// A tiny w: the stable forms keep full accuracy (the textbook form loses it all).
TEST(Cable, SmallWeightTendsToTheStraightElasticCable) {
  const double Fx = 300.0, Fz = -180.0, L0 = 10.0, EA0 = 3e3;
  const double Ta = std::hypot(Fx, Fz);
  for (double w : {1e-6, 1e-9, 1e-12}) {
    const CableEnd<double> e = catena::irvine_end(Fx, Fz, L0, EA0, w);
    // First order in w: x and z move by O(w L0^2 / T) from the straight cable.
    const double tol = 10.0 * w * L0 * L0 / Ta + 1e-14 * L0;
    EXPECT_NEAR(e.x, Fx * L0 * (1.0 / EA0 + 1.0 / Ta), tol) << w;
    EXPECT_NEAR(e.z, Fz * L0 * (1.0 / EA0 + 1.0 / Ta) - w * L0 * L0 / (2 * EA0), tol) << w;
  }
  const CableEnd<double> e0 = catena::irvine_end(Fx, Fz, L0, EA0, 0.0);
  EXPECT_DOUBLE_EQ(e0.x, Fx * L0 * (1.0 / EA0 + 1.0 / Ta));
  EXPECT_DOUBLE_EQ(e0.z, Fz * L0 * (1.0 / EA0 + 1.0 / Ta));
}

// model.md's partial derivatives (the test oracle) against the dual-number Jacobian.
TEST(Cable, DualJacobianMatchesTheHandWrittenPartials) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  using D = Dual<double, 3>;
  for (int k = 0; k < 200; ++k) {
    const double Fx = 10.0 + 500.0 * u01(rng), Fz = (2.0 * u01(rng) - 1.0) * 400.0;
    const double L0 = 0.5 + 40.0 * u01(rng), EA0 = 1e3 + 1e6 * u01(rng), w = 0.1 + 10.0 * u01(rng);
    const auto e = catena::irvine_end(D::variable(Fx, 0), D::variable(Fz, 1), D::variable(L0, 2), EA0, w);
    const double Ta = std::hypot(Fx, Fz), Fb = Fz - w * L0, Tb = std::hypot(Fx, Fb);
    const double dxdFx = L0 / EA0 + (std::asinh(Fz / Fx) - std::asinh(Fb / Fx)) / w + (Fb / Tb - Fz / Ta) / w;
    const double dxdFz = (Fx / w) * (1 / Ta - 1 / Tb);
    const double dxdL0 = Fx / EA0 + Fx / Tb;
    const double dzdFx = (Fx / Ta - Fx / Tb) / w;
    const double dzdFz = L0 / EA0 + (Fz / Ta - Fb / Tb) / w;
    const double dzdL0 = Fb / EA0 + Fb / Tb;
    const double want[2][3] = {{dxdFx, dxdFz, dxdL0}, {dzdFx, dzdFz, dzdL0}};
    const D* got[2] = {&e.x, &e.z};
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < 3; ++c) {
        const double scale = std::fabs(want[r][c]) + std::fabs(want[r][0]) + std::fabs(want[r][1]) * 1e-3 + 1e-12;
        EXPECT_NEAR(got[r]->v[c], want[r][c], 1e-8 * scale) << "row " << r << " col " << c;
      }
    // The 2 x 2 block in (Fx, Fz) is symmetric positive definite (model.md).
    EXPECT_NEAR(dxdFz, dzdFx, 1e-10 * (std::fabs(dxdFz) + 1e-12));
    EXPECT_GT(dxdFx, 0.0);
    EXPECT_GT(dxdFx * dzdFz - dxdFz * dzdFx, 0.0);
  }
}

// Over boxes that straddle the branch choices (sign of Fz, of Fb, the pieces of eq. (4)), the
// interval evaluation contains the point values.
TEST(Cable, IntervalEnclosuresContainPointValues) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const double EA0 = 3e3, w = 7.75;
  const Interval boxes[][3] = {
      {{100, 300}, {-200, -100}, {5, 15}},  // Fz < 0, Fb < 0
      {{100, 300}, {-20, 30}, {5, 15}},     // Fz straddles 0
      {{100, 300}, {20, 60}, {1, 15}},      // Fb straddles 0
      {{100, 300}, {200, 300}, {1, 5}},     // both > 0
      {{1, 3}, {-5, 5}, {0.1, 2}},          // small Fx
  };
  for (const auto& B : boxes) {
    using DI = Dual<Interval, 3>;
    const auto EI = catena::irvine_end(DI::variable(B[0], 0), DI::variable(B[1], 1), DI::variable(B[2], 2), EA0, w);
    const auto LI = catena::lowest_altitude(DI::variable(B[0], 0), DI::variable(B[1], 1), DI::variable(B[2], 2), EA0, w);
    for (int k = 0; k < 300; ++k) {
      double p[3];
      for (int i = 0; i < 3; ++i) p[i] = B[i].lo() + (B[i].hi() - B[i].lo()) * u01(rng);
      using D = Dual<double, 3>;
      const auto e = catena::irvine_end(D::variable(p[0], 0), D::variable(p[1], 1), D::variable(p[2], 2), EA0, w);
      const auto l = catena::lowest_altitude(D::variable(p[0], 0), D::variable(p[1], 1), D::variable(p[2], 2), EA0, w);
      EXPECT_TRUE(contains(EI.x.a, e.x.a)) << EI.x.a << " " << e.x.a;
      EXPECT_TRUE(contains(EI.z.a, e.z.a)) << EI.z.a << " " << e.z.a;
      EXPECT_TRUE(contains(LI.a, l.a)) << LI.a << " " << l.a;
      for (int c = 0; c < 3; ++c) {
        EXPECT_TRUE(contains(EI.x.v[c], e.x.v[c]));
        EXPECT_TRUE(contains(EI.z.v[c], e.z.v[c]));
        EXPECT_TRUE(contains(LI.v[c], l.v[c])) << c << " " << LI.v[c] << " " << l.v[c];
      }
    }
  }
}

TEST(Cable, IdealCableIsStraight) {
  const auto e = catena::ideal_end(3.0, -4.0, 10.0);
  EXPECT_DOUBLE_EQ(e.x, 6.0);
  EXPECT_DOUBLE_EQ(e.z, -8.0);
  EXPECT_DOUBLE_EQ(catena::tension_b_sq(3.0, -4.0), 25.0);
  EXPECT_DOUBLE_EQ(catena::tension_a_sq(3.0, -4.0, 2.0, 0.5), 9.0 + 25.0);
}

}  // namespace
