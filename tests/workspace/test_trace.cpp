// The tracer against independent computations: the ideal-cable workspace from a dense point-wise
// classification (a linear solve per pose), the model's equations at every sagging vertex, and a
// MARIONET-CRANE slice against the values committed here.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "catena/interval/jacobian.hpp"
#include "catena/robots/ideal.hpp"
#include "catena/robots/systems.hpp"
#include "catena/solvers/newton.hpp"
#include "catena/verify/compare.hpp"
#include "catena/workspace/geometry.hpp"
#include "catena/workspace/tracer.hpp"

using namespace catena;
using namespace catena::workspace;

namespace {

// The area of the MARIONET-CRANE slice (z = 2 m, T = 505 N, start (2, 8)) as traced by this code.
constexpr double kExpectedArea = 5.786;  // m^2

Robot crane() { return load_robot(std::string(CATENA_SOURCE_DIR) + "/robots/marionet-crane.json"); }

TraceOptions crane_slice(const Robot& r) {
  TraceOptions o;
  o.z = r.slice.z;
  o.T = r.tension_limit;
  o.start_x = r.slice.start.x();
  o.start_y = r.slice.start.y();
  return o;
}

bool in_regions(const Report& rep, const P2& p) {
  for (const Region& g : rep.regions) {
    if (!point_in_polygon(g.polygon, p)) continue;
    bool hole = false;
    for (const auto& h : g.holes) hole = hole || point_in_polygon(h, p);
    if (!hole) return true;
  }
  return false;
}

double distance_to_border(const Report& rep, const P2& p) {
  double d = 1e300;
  for (const Arc& a : rep.arcs)
    for (std::size_t k = 0; k + 1 < a.vertices.size(); ++k)
      d = std::min(d, distance_to_segment(p, {a.vertices[k].x, a.vertices[k].y}, {a.vertices[k + 1].x, a.vertices[k + 1].y}));
  return d;
}

// The certified slice, traced once for the tests that need it.
const Report& certified_crane() {
  static const Report rep = [] {
    const Robot r = crane();
    return trace(r, crane_slice(r));
  }();
  return rep;
}

}  // namespace

TEST(Trace, IdealCablesAgreeWithPointwiseClassification) {
  const Robot r = crane();
  TraceOptions o = crane_slice(r);
  o.ideal = true;
  const Report rep = trace(r, o);
  ASSERT_FALSE(rep.regions.empty());
  Robot ri = r;
  for (Cable& c : ri.cables) c.ideal = true;
  const CdprModel m(ri);
  const double h = 0.25;
  int checked = 0, agree = 0;
  // The region connected to the start: the grid is classified by the linear solve, and must match
  // the traced regions away from the border (one grid step).
  for (double x = -2.0; x <= 8.0; x += h)
    for (double y = 0.0; y <= 14.0; y += h) {
      if (distance_to_border(rep, {x, y}) < h) continue;
      const auto tau = catena::ideal_tensions(m, Eigen::Vector3d(x, y, o.z));
      ASSERT_TRUE(tau);
      bool inside = true;
      for (int i = 0; i < 6; ++i) inside = inside && (*tau)(i) >= 1.0 && (*tau)(i) <= o.T;  // slack bound 1 N
      const bool traced = in_regions(rep, {x, y});
      // The tracer finds the component of the start pose only: points classified inside but far
      // from it are not part of the claim.
      if (traced || inside) {
        ++checked;
        agree += traced == inside;
        if (traced != inside) ADD_FAILURE() << "(" << x << ", " << y << "): traced " << traced << ", linear solve " << inside;
      }
    }
  EXPECT_GT(checked, 50);
  EXPECT_EQ(agree, checked);
}

TEST(Trace, MarionetCraneSlice) {
  const Robot r = crane();
  const TraceOptions o = crane_slice(r);
  const Report& rep = certified_crane();
  const CdprModel m(r);

  // Every sagging vertex satisfies IK + its leading equation.
  for (const Arc& a : rep.arcs) {
    if (a.kind != ConstraintKind::tension) continue;
    for (const Vertex& v : a.vertices) {
      std::array<double, 19> z;
      std::copy(v.q.begin(), v.q.begin() + 18, z.begin());
      z[18] = v.x;
      const BorderSystem<6, 1> sys(m, {Limit{LimitKind::tension_b, a.leading[0].cable - 1, o.T}},
                                   Eigen::Vector3d(0, v.y, o.z), 0);
      for (double f : catena::evaluate(sys, z)) ASSERT_LT(std::fabs(f), 1e-10) << "arc " << a.id;
    }
  }
  // The first extremal poses have leading cables 4, 5, 6 (as in the paper).
  std::set<int> first;
  for (const Arc& a : rep.arcs)
    if (a.start.rfind("extremal", 0) == 0) first.insert(a.leading[0].cable);
  EXPECT_EQ(first, (std::set<int>{4, 5, 6}));
  // After completion the border is closed: every arc ends at end-points at both ends, and every
  // end-point joins two arcs.
  std::set<int> all;
  for (const Arc& a : rep.arcs) {
    if (a.kind == ConstraintKind::singular) continue;
    all.insert(a.leading[0].cable);
    EXPECT_EQ(a.stop_forward.kind, StopKind::end_point) << "arc " << a.id;
    EXPECT_EQ(a.stop_backward.kind, StopKind::end_point) << "arc " << a.id;
  }
  for (const EndPoint& e : rep.end_points) EXPECT_EQ(e.arcs.size(), 2u) << "end-point " << e.id;
  // Values of this implementation, committed with the test (see docs/report.md).
  EXPECT_EQ(all, (std::set<int>{3, 4, 5, 6}));
  EXPECT_EQ(rep.end_points.size(), 4u);
  // The certified enumeration at the start pose (L0 <= 100 m) finds one admissible IK solution and
  // leaves nothing undecided: one branch.
  EXPECT_EQ(rep.counts.at("ik_certified"), 1);
  EXPECT_EQ(rep.counts.at("ik_undecided"), 0);
  EXPECT_EQ(rep.counts.at("branches"), 1);
  EXPECT_NEAR(rep.union_area, kExpectedArea, 0.02 * kExpectedArea);
  long certified = rep.counts.at("certified_vertices"), vertices = rep.counts.at("vertices");
  EXPECT_GT(certified, vertices * 9 / 10);
}

// --float (fixed 0.25 m steps, no Kantorovich) must find the same border as the certified trace:
// the same arcs (branch, leading cable), polylines within 5 cm (a fifth of its step), the same area.
// It used to trace S5 twice (the extremal pose y+ was not recognised on the arc from x+ because
// cable 6's force is near 0 there) and its regions collapsed to slivers (4.5e-4 m^2).
TEST(Trace, FloatTraceAgreesWithCertified) {
  const Robot r = crane();
  TraceOptions o = crane_slice(r);
  o.certified = false;
  const Report fl = trace(r, o);
  const Report& cert = certified_crane();
  const catena::verify::Comparison c = catena::verify::compare_reports(fl, cert);
  EXPECT_TRUE(c.only_a.empty()) << c.only_a.size() << " arcs only in the --float trace";
  EXPECT_TRUE(c.only_b.empty()) << c.only_b.size() << " arcs only in the certified trace";
  EXPECT_EQ(c.matched.size(), cert.arcs.size());
  EXPECT_LT(c.max_hausdorff, 0.05);  // measured 0.022 m: the chords of 0.25 m steps
  EXPECT_TRUE(fl.crossings.empty());
  EXPECT_EQ(fl.end_points.size(), cert.end_points.size());
  EXPECT_NEAR(fl.union_area, cert.union_area, 0.01 * cert.union_area);
}

// A face that no IK continuation from its border reaches is neither inside nor outside: it is
// counted and noted, not dropped. --float at T = 520 N traces no singular curve, so the one face
// bounded by the arcs holds both sheets of the fold, and every path into it crosses the fold.
TEST(Trace, FacesNoContinuationReachesAreReported) {
  const Robot r = crane();
  TraceOptions o = crane_slice(r);
  o.T = 520.0;
  o.certified = false;
  const Report fl = trace(r, o);
  ASSERT_TRUE(fl.counts.count("faces_unreached"));
  EXPECT_GE(fl.counts.at("faces_unreached"), 1);
  EXPECT_TRUE(std::any_of(fl.notes.begin(), fl.notes.end(), [](const std::string& n) {
    return n.find("that no IK continuation from their border reached") != std::string::npos;
  }));
  EXPECT_FALSE(certified_crane().counts.count("faces_unreached")) << "every face of the 505 N slice is reached";
}

// The T = 520 N slice (notes of issue 5): the IK fold between the start sheet (a) and a second
// sheet (b) enters the workspace, S5 and S4 cross at M = (1.8433, 10.4017) on different sheets,
// and a singular curve bounds the regions of both sheets (Fig. 5). The regions come from the
// arrangement of arcs and curves; they are checked here against a point-wise classification that
// does not use them: at each sample, floating-point IK solutions by Newton, the sheet told apart by
// the sign of det J_q (it flips at the fold), admissible when Fx > 0 and H_j <= T^2.
namespace {

constexpr double kT520 = 520.0;

struct Sheets {
  const CdprModel* m;
  double z, T;
  using Q18 = std::array<double, 18>;
  bool solve(double x, double y, Q18& q, double* det_sign) const {
    const BorderSystem<6, 0> ik(*m, {}, Eigen::Vector3d(x, y, z));
    NewtonOptions no;
    no.max_iterations = 40;
    no.damped = true;
    if (!newton(ik, q, no).converged) return false;
    Eigen::Matrix<double, 18, 1> f;
    Eigen::Matrix<double, 18, 18> J;
    evaluate_with_jacobian(ik, q, f, J);
    *det_sign = J.partialPivLu().determinant() > 0.0 ? 1.0 : -1.0;
    return true;
  }
  bool admissible(const Q18& q) const {
    for (int j = 0; j < 6; ++j)
      if (!(q[3 * j] > 0.0) || q[3 * j] * q[3 * j] + q[3 * j + 1] * q[3 * j + 1] > T * T) return false;
    return true;
  }
};

double q_jump(const std::array<double, 18>& a, const std::array<double, 18>& b) {
  double d = 0.0;
  for (int k = 0; k < 18; ++k) d = std::max(d, std::fabs(a[k] - b[k]) / std::max({std::fabs(a[k]), k % 3 == 2 ? 1.0 : 10.0}));
  return d;
}

}  // namespace

TEST(Trace, RegionsBoundedBySingularCurve520N) {
  const Robot r = crane();
  TraceOptions o = crane_slice(r);
  o.T = kT520;
  const Report rep = trace(r, o);
  const CdprModel m(r);
  const Sheets sh{&m, o.z, o.T};

  std::vector<const Arc*> folds;
  for (const Arc& a : rep.arcs)
    if (a.kind == ConstraintKind::singular) folds.push_back(&a);
  ASSERT_EQ(folds.size(), 1u) << "one singular curve inside the 520 N workspace";
  const Arc& F = *folds[0];
  ASSERT_GE(F.vertices.size(), 10u);

  // Both ends of the curve stop at a tension bound and are solved on the fold there: listed as
  // end-points (singular, tension j) with the curve's end vertex, H_j = T^2 and every vertex of
  // the curve satisfying the singular system with the one normalisation c = v_mid / |v_mid|^2.
  ASSERT_EQ(rep.counts.at("fold_ends"), 2);
  std::array<double, 18> c_mid;
  {
    const std::vector<double>& vm = F.vertices[F.vertices.size() / 2].q;
    ASSERT_EQ(vm.size(), 36u);
    double s2 = 0.0;
    for (int k = 0; k < 18; ++k) s2 += vm[18 + k] * vm[18 + k];
    for (int k = 0; k < 18; ++k) c_mid[k] = vm[18 + k] / s2;
  }
  for (std::size_t k = 0; k < F.vertices.size(); ++k) {
    const Vertex& v = F.vertices[k];
    std::array<double, 37> w;
    std::copy(v.q.begin(), v.q.end(), w.begin());
    w[36] = v.x;
    double worst = 0.0;
    for (double f : catena::evaluate(SingularSystem<6>(m, Eigen::Vector3d(v.x, v.y, o.z), 0, c_mid), w))
      worst = std::max(worst, std::fabs(f));
    EXPECT_LT(worst, 1e-10);
    // The reported residual is the one with the curve's normalisation (at the fold ends, of the
    // fold-end system: these rows and the tension row).
    if (k == 0 || k + 1 == F.vertices.size()) EXPECT_LE(worst, v.residual);
    else EXPECT_EQ(v.residual, worst);
  }
  int fold_ends = 0;
  for (const EndPoint& e : rep.end_points) {
    if (e.leading.empty() || e.leading[0].kind != ConstraintKind::singular) continue;
    ++fold_ends;
    ASSERT_EQ(e.leading.size(), 2u);
    EXPECT_EQ(e.leading[1].kind, ConstraintKind::tension);
    EXPECT_EQ(e.arcs, std::vector<int>{F.id});
    const bool front = e.x == F.vertices.front().x && e.y == F.vertices.front().y && e.q == F.vertices.front().q;
    const bool back = e.x == F.vertices.back().x && e.y == F.vertices.back().y && e.q == F.vertices.back().q;
    EXPECT_TRUE(front || back) << "a fold end is an end vertex of its curve";
    const int j = e.leading[1].cable - 1;
    EXPECT_NEAR((e.q[3 * j] * e.q[3 * j] + e.q[3 * j + 1] * e.q[3 * j + 1]) / (o.T * o.T), 1.0, 1e-12);
  }
  EXPECT_EQ(fold_ends, 2);

  // The regions with the singular curve on their border: one per sheet.
  std::vector<const Region*> along;
  for (const Region& g : rep.regions)
    if (std::find(g.arcs.begin(), g.arcs.end(), F.id) != g.arcs.end()) along.push_back(&g);
  ASSERT_EQ(along.size(), 2u) << "both sheets that meet at the fold end on the singular curve";
  EXPECT_NE(along[0]->branch, along[1]->branch);
  const Region& big = along[0]->area > along[1]->area ? *along[0] : *along[1];
  const Region& lens = along[0]->area > along[1]->area ? *along[1] : *along[0];

  // The sheet of the start pose: its det J_q sign.
  auto q0 = float_ik(m, o.start_x, o.start_y, o.z);
  ASSERT_TRUE(q0);
  std::array<double, 18> qs = *q0;
  double sign_a = 0.0;
  ASSERT_TRUE(sh.solve(o.start_x, o.start_y, qs, &sign_a));

  // Sheet b point-wise, on a grid in the frame of the singular curve's chord (s along it, n across,
  // 2 mm x 0.1 mm: the region is millimetres thin), by flood fill from a point next to the fold:
  // Newton from a neighbour, the sheet kept by the sign of det J_q. Its area is the count of
  // admissible points times the cell.
  const P2 P1{F.vertices.front().x, F.vertices.front().y}, P2e{F.vertices.back().x, F.vertices.back().y};
  const double chord = std::hypot(P2e[0] - P1[0], P2e[1] - P1[1]);
  const P2 es{(P2e[0] - P1[0]) / chord, (P2e[1] - P1[1]) / chord};
  const double ds = 2e-3, dn = 1e-4;
  const int ns = int(std::ceil((chord + 0.2) / ds)), nn = 200;  // s in [-0.1, chord + 0.1], |n| < 10 mm
  auto at = [&](int i, int j) {
    const double s = -0.1 + i * ds, t = (j - nn / 2) * dn;
    return P2{P1[0] + s * es[0] - t * es[1], P1[1] + s * es[1] + t * es[0]};
  };
  std::vector<signed char> seen_b(ns * nn, 0);
  std::vector<std::array<double, 18>> qb(ns * nn);
  std::vector<int> todo;
  {
    // The seed: the solution at the crossing M of S4 and S5 on the sheet that is not the start's.
    ASSERT_EQ(rep.crossings.size(), 1u);
    const Crossing& M = rep.crossings[0];
    const int i0b = int(std::lround((((M.x - P1[0]) * es[0] + (M.y - P1[1]) * es[1]) + 0.1) / ds));
    const int j0b = nn / 2 + int(std::lround(((M.y - P1[1]) * es[0] - (M.x - P1[0]) * es[1]) / dn));
    ASSERT_TRUE(i0b >= 0 && i0b < ns && j0b >= 0 && j0b < nn);
    const P2 p = at(i0b, j0b);
    for (const auto& qm : M.q) {
      std::array<double, 18> q;
      std::copy(qm.begin(), qm.begin() + 18, q.begin());
      double sg;
      if (todo.empty() && sh.solve(p[0], p[1], q, &sg) && sg != sign_a) {
        qb[i0b * nn + j0b] = q;
        seen_b[i0b * nn + j0b] = 1;
        todo.push_back(i0b * nn + j0b);
      }
    }
  }
  ASSERT_FALSE(todo.empty()) << "no solution of the second sheet next to the fold";
  long admissible_b = 0;
  for (std::size_t head = 0; head < todo.size(); ++head) {
    const int c = todo[head], i = c / nn, j = c % nn;
    admissible_b += sh.admissible(qb[c]);
    static constexpr int kSteps[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    for (const auto& [di, dj] : kSteps) {
      const int a = i + di, b = j + dj;
      if (a < 0 || a >= ns || b < 0 || b >= nn || seen_b[a * nn + b]) continue;
      seen_b[a * nn + b] = 1;
      std::array<double, 18> q = qb[c];
      double sg;
      const P2 p = at(a, b);
      if (sh.solve(p[0], p[1], q, &sg) && sg != sign_a && q_jump(q, qb[c]) < 0.05) {
        qb[a * nn + b] = q;
        todo.push_back(a * nn + b);
      }
    }
  }
  const double area_b = double(admissible_b) * ds * dn;
  double region_b = 0.0;
  for (const Region& g : rep.regions)
    if (g.branch == lens.branch) region_b += g.area;
  std::printf("520 N: sheet b: regions %.4g m^2 (the one along the fold %.4g), point-wise %.4g m^2 (%ld of %zu "
              "points); sheet a region %.4f m^2, union %.4f m^2\n",
              region_b, lens.area, area_b, admissible_b, todo.size(), big.area, rep.union_area);
  EXPECT_GT(admissible_b, 100);
  EXPECT_NEAR(region_b, area_b, 0.15 * area_b);

  // Sheet a point-wise on a 0.1 m grid, by continuation from the start pose (flood fill over the
  // grid, Newton from a neighbour, same det sign): where it is admissible must be where the traced
  // region of sheet a is, away from the border (one grid step).
  const double h = 0.1;
  const int nx = 100, ny = 140;  // x in [-2, 8), y in [0, 14)
  auto idx = [&](int i, int j) { return i * ny + j; };
  std::vector<signed char> state(nx * ny, -1);  // 1: the sheet reached there
  std::vector<std::array<double, 18>> qg(nx * ny);
  std::vector<int> queue;
  const int i0 = int(std::lround((o.start_x + 2.0) / h)), j0 = int(std::lround(o.start_y / h));
  {
    std::array<double, 18> q = qs;
    double sg;
    ASSERT_TRUE(sh.solve(-2.0 + i0 * h, j0 * h, q, &sg));
    qg[idx(i0, j0)] = q;
    state[idx(i0, j0)] = 1;
    queue.push_back(idx(i0, j0));
  }
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const int c = queue[head], i = c / ny, j = c % ny;
    if (!sh.admissible(qg[c])) continue;  // continue the sheet only through admissible points
    static constexpr int kNeighbours[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    for (const auto& [di, dj] : kNeighbours) {
      const int a = i + di, b = j + dj;
      if (a < 0 || a >= nx || b < 0 || b >= ny || state[idx(a, b)] >= 0) continue;
      std::array<double, 18> q = qg[c];
      double sg;
      // A failure leaves the point to its other neighbours.
      if (!(sh.solve(-2.0 + a * h, b * h, q, &sg) && sg == sign_a && q_jump(q, qg[c]) < 0.5)) continue;
      state[idx(a, b)] = 1;
      qg[idx(a, b)] = q;
      queue.push_back(idx(a, b));
    }
  }
  int checked = 0, agree = 0, undecided = 0;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      const P2 p{-2.0 + i * h, j * h};
      if (distance_to_border(rep, p) < h) continue;
      bool traced = point_in_polygon(big.polygon, p);
      for (const auto& hole : big.holes) traced = traced && !point_in_polygon(hole, p);
      bool pointwise = state[idx(i, j)] == 1 && sh.admissible(qg[idx(i, j)]);
      if (state[idx(i, j)] != 1) {
        // Not reached by the flood fill (Newton from a neighbour failed): Newton from the
        // ideal-cable solution; when that finds no solution on sheet a either, the point is
        // left undecided rather than counted as outside.
        auto qf = float_ik(m, p[0], p[1], o.z);
        double sg = 0.0;
        if (!qf || !sh.solve(p[0], p[1], *qf, &sg) || sg != sign_a) {
          undecided += traced;  // outside the traced region, no solution is the expected answer
          continue;
        }
        pointwise = sh.admissible(*qf);
      }
      if (traced || pointwise) {
        ++checked;
        agree += traced == pointwise;
        if (traced != pointwise) ADD_FAILURE() << "(" << p[0] << ", " << p[1] << "): region of sheet a " << traced
                                               << ", point-wise " << pointwise;
      }
    }
  std::printf("520 N: sheet a on the 0.1 m grid: %d points agree of %d, %d undecided\n", agree, checked, undecided);
  EXPECT_GT(checked, 300);
  EXPECT_LT(undecided, checked / 50);
  EXPECT_EQ(agree, checked);
}
