// The tracer for more than 6 cables on COGIRO (paper IV-C: z = 2 m, T = 470 N, start (0, 0)).
// One sagging and one ideal trace of cogiro-calibrated.json are shared by the tests below; each
// test checks them against computations the tracer does not share: the residuals of the model's
// border systems, the tension margin by Ipopt at random points, and a point-wise linear program.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <stdexcept>
#include <string>

#include "catena/interval/jacobian.hpp"
#include "catena/robots/ik.hpp"
#include "catena/robots/kkt_systems.hpp"
#include "catena/robots/systems.hpp"
#include "catena/solvers/krawczyk.hpp"
#include "catena/workspace/geometry.hpp"
#include "catena/workspace/redundant.hpp"
#include "../../workspace/src/redundant_systems.hpp"

namespace {

using namespace catena;
using namespace catena::workspace;

const std::string kRobots = std::string(CATENA_SOURCE_DIR) + "/robots/";

TraceOptions paper_options(const Robot& r) {
  TraceOptions o;
  o.z = r.slice.z;
  o.T = r.tension_limit;
  o.start_x = r.slice.start.x();
  o.start_y = r.slice.start.y();
  return o;
}

const Robot& calibrated() {
  static const Robot r = load_robot(kRobots + "cogiro-calibrated.json");
  return r;
}

// The whole slice in floating point (--float, step 0.05 m): the certified one takes minutes.
TraceOptions float_options(const Robot& r) {
  TraceOptions o = paper_options(r);
  o.certified = false;
  o.step = 0.05;
  return o;
}

const Report& sagging() {
  static const Report rep = trace_redundant(calibrated(), float_options(calibrated()));
  return rep;
}

const Report& ideal() {
  static const Report rep = [] {
    TraceOptions o = float_options(calibrated());
    o.ideal = true;
    return trace_redundant(calibrated(), o);
  }();
  return rep;
}

// Certified: the extremal stage and the first vertices of the four first arcs.
const Report& certified_start() {
  static const Report rep = [] {
    TraceOptions o = paper_options(calibrated());
    o.max_arcs = 4;
    o.max_vertices = 4;
    o.regions = false;
    return trace_redundant(calibrated(), o);
  }();
  return rep;
}

Limit limit_of(const Leading& l, double T) {
  if (l.kind == ConstraintKind::tension) return {LimitKind::tension_b, l.cable - 1, T};
  if (l.kind == ConstraintKind::slack) return {LimitKind::tension_b, l.cable - 1, 1.0};
  throw std::runtime_error("unexpected leading kind " + to_string(l.kind));
}

// |f|_inf of the arc system (IK + three leading constraints) at a vertex, x free.
double arc_residual(const CdprModel& m, const Arc& a, const Vertex& v, double z, double T) {
  std::array<Limit, 3> lim;
  for (int j = 0; j < 3; ++j) lim[j] = limit_of(a.leading[j], T);
  const BorderSystem<8, 3> sys(m, lim, Eigen::Vector3d(0, v.y, z), 0);
  std::array<double, 25> x;
  std::copy(v.q.begin(), v.q.begin() + 24, x.begin());
  x[24] = v.x;
  double r = 0.0;
  for (double f : evaluate(sys, x)) r = std::max(r, std::fabs(f));
  return r;
}

double end_point_residual(const CdprModel& m, const EndPoint& e, double z, double T) {
  std::array<Limit, 4> lim;
  for (int j = 0; j < 4; ++j) lim[j] = limit_of(e.leading[j], T);
  const BorderSystem<8, 4> sys(m, lim, Eigen::Vector3d(0, 0, z));
  std::array<double, 26> x;
  std::copy(e.q.begin(), e.q.begin() + 24, x.begin());
  x[24] = e.x;
  x[25] = e.y;
  double r = 0.0;
  for (double f : evaluate(sys, x)) r = std::max(r, std::fabs(f));
  return r;
}

bool in_workspace(const Report& rep, double x, double y) {
  for (const Region& r : rep.regions) {
    Polyline p(r.polygon.begin(), r.polygon.end());
    if (!point_in_polygon(p, {x, y})) continue;
    bool hole = false;
    for (const auto& h : r.holes) hole = hole || point_in_polygon(Polyline(h.begin(), h.end()), {x, y});
    if (!hole) return true;
  }
  return false;
}

double distance_to_arcs(const Report& rep, double x, double y) {
  double d = INFINITY;
  for (const Arc& a : rep.arcs)
    for (std::size_t k = 0; k + 1 < a.vertices.size(); ++k)
      d = std::min(d, distance_to_segment({x, y}, {a.vertices[k].x, a.vertices[k].y},
                                          {a.vertices[k + 1].x, a.vertices[k + 1].y}));
  return d;
}

// The min-max tension by Ipopt (robots/ik.hpp), +inf where there is no IK solution.
double margin(const CdprModel& m, double x, double y, double z) {
  try {
    return solve_ik(m, Eigen::Vector3d(x, y, z)).max_tension;
  } catch (const PoseOutsideWorkspace&) {
    return INFINITY;
  }
}

TEST(RedundantTrace, StartOutsideTheWorkspaceIsAnError) {
  // Table II as printed: the min-max tension at (0, 0, 2) is about 778 N > 470 N.
  const Robot r = load_robot(kRobots + "cogiro.json");
  try {
    trace_redundant(r, paper_options(r));
    FAIL() << "no error for a start outside the workspace";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("outside the workspace"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << "one line";
  }
}

TEST(RedundantTrace, CertifiedExtremalPosesAndSteps) {
  const Report& rep = certified_start();
  const CdprModel m(calibrated());
  EXPECT_EQ(rep.counts.at("extremal_poses"), 4);
  ASSERT_EQ(rep.arcs.size(), 4u);
  long certified = 0;
  for (const Arc& a : rep.arcs) {
    EXPECT_EQ(a.start.find("uncertified"), std::string::npos) << "arc " << a.id << ": " << a.start;
    for (const Vertex& v : a.vertices) {
      certified += v.certified;
      EXPECT_LE(arc_residual(m, a, v, rep.slice.z, rep.slice.T), 1e-10) << "arc " << a.id;
    }
  }
  EXPECT_GT(certified, 8);
  EXPECT_GT(rep.counts.at("kantorovich_tests"), 8);
}

TEST(RedundantTrace, FindsFourBorderPointsAndClosedArcs) {
  const Report& rep = sagging();
  EXPECT_EQ(rep.cables, 8);
  EXPECT_EQ(rep.counts.at("extremal_poses"), 4);
  ASSERT_GE(rep.arcs.size(), 4u);
  for (const Arc& a : rep.arcs) {
    // Arcs of three cables (q: 24 unknowns) and stationary pieces of 2 or 1 (q, mu, lambdas).
    ASSERT_GE(a.leading.size(), 1u) << "arc " << a.id;
    ASSERT_LE(a.leading.size(), 3u) << "arc " << a.id;
    const std::size_t qn = a.leading.size() == 3 ? 24u : 24u + 22u + a.leading.size() - 1u;
    for (const Vertex& v : a.vertices) EXPECT_EQ(v.q.size(), qn);
  }
  EXPECT_GT(rep.union_area, 1.0);
  // The hull: arcs between a face inside and the unbounded face (outer, or mixed where more than
  // 10% of the vertices have KKT multipliers of mixed signs).
  EXPECT_GT(rep.counts.at("outer_arcs") + rep.counts.at("mixed_arcs"), 3);
  EXPECT_GT(rep.counts.at("interior_arcs"), 0);
}

TEST(RedundantTrace, BorderVerticesSatisfyTheirEquations) {
  const Report& rep = sagging();
  const CdprModel m(calibrated());
  long checked = 0;
  for (const Arc& a : rep.arcs)
    for (std::size_t k = 0; k < a.vertices.size() && a.leading.size() == 3; ++k) {
      const Vertex& v = a.vertices[k];
      const bool bound_end = (k + 1 == a.vertices.size() && a.stop_forward.kind == StopKind::bound) ||
                             (k == 0 && a.stop_backward.kind == StopKind::bound);
      if (bound_end) continue;  // interpolated where another constraint met its bound
      EXPECT_LE(arc_residual(m, a, v, rep.slice.z, rep.slice.T), 1e-10) << "arc " << a.id << " vertex " << k;
      ++checked;
    }
  EXPECT_GT(checked, 20);
  for (const EndPoint& e : rep.end_points) {
    EXPECT_EQ(e.leading.size(), 4u);
    EXPECT_LE(end_point_residual(m, e, rep.slice.z, rep.slice.T), 1e-10) << "end-point " << e.id;
  }
}

TEST(RedundantTrace, InsidePointsHaveMarginBelowTOutsidePointsAbove) {
  const Report& rep = sagging();
  const CdprModel m(calibrated());
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (const Arc& a : rep.arcs)
    for (const Vertex& v : a.vertices) {
      x0 = std::min(x0, v.x), x1 = std::max(x1, v.x);
      y0 = std::min(y0, v.y), y1 = std::max(y1, v.y);
    }
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(x0 - 1.0, x1 + 1.0), uy(y0 - 1.0, y1 + 1.0);
  int inside = 0, outside = 0;
  for (int it = 0; it < 400 && (inside < 15 || outside < 15); ++it) {
    const double x = ux(rng), y = uy(rng);
    const bool in = in_workspace(rep, x, y);
    // Too close to the border to tell (the float trace's chords, Ipopt's tolerance).
    if (distance_to_arcs(rep, x, y) < 0.02) continue;
    if ((in && inside >= 15) || (!in && outside >= 15)) continue;
    const double t = margin(m, x, y, rep.slice.z);
    if (in) {
      EXPECT_LE(t, rep.slice.T) << "(" << x << ", " << y << ") is inside the traced workspace";
      ++inside;
    } else {
      EXPECT_GT(t, rep.slice.T) << "(" << x << ", " << y << ") is outside the traced workspace";
      ++outside;
    }
  }
  EXPECT_EQ(inside, 15);
  EXPECT_EQ(outside, 15);
  // Issue 7: margin 453.79 N < T with cables 3 and 4 active, beyond the arcs of three cables;
  // the stationary pieces put it inside.
  EXPECT_TRUE(in_workspace(rep, -4.51, 2.27));
  EXPECT_LT(margin(m, -4.51, 2.27, rep.slice.z), rep.slice.T);
}

// The residuals of a stationary piece's vertex, computed without robots/kkt_systems.hpp: the IK
// residuals, H_j = T^2 for its k cables, and sum_j lambda_j grad_q (H_j / T^2) + J_q^T mu = 0 with
// J_q from IkSystem<8> (the dual type over all 24 unknowns) and grad H_j written out.
struct PieceCheck {
  double ik = 0.0, leading = 0.0, stationarity = 0.0, max_other = 0.0;
  std::vector<double> lambda;
};

PieceCheck check_piece_vertex(const CdprModel& m, const Arc& a, const Vertex& v, double z, double T) {
  PieceCheck c;
  const int k = int(a.leading.size());
  EXPECT_EQ(v.q.size(), std::size_t(24 + 22 + k - 1));
  std::array<double, 24> q;
  std::copy(v.q.begin(), v.q.begin() + 24, q.begin());
  const IkSystem<8> ik(m, Eigen::Vector3d(v.x, v.y, z));
  Eigen::Matrix<double, 22, 1> f;
  Eigen::Matrix<double, 22, 24> J;
  evaluate_with_jacobian(ik, q, f, J);
  c.ik = f.lpNorm<Eigen::Infinity>();
  Eigen::Map<const Eigen::Matrix<double, 22, 1>> mu(v.q.data() + 24);
  double first = 1.0;
  for (int j = 1; j < k; ++j) first -= v.q[24 + 22 + j - 1];
  c.lambda.push_back(first);
  for (int j = 1; j < k; ++j) c.lambda.push_back(v.q[24 + 22 + j - 1]);
  Eigen::Matrix<double, 24, 1> st = J.transpose() * mu;
  std::vector<int> lead;
  for (int j = 0; j < k; ++j) {
    const int i = a.leading[j].cable - 1;
    lead.push_back(i);
    c.leading = std::max(c.leading, std::fabs((q[3 * i] * q[3 * i] + q[3 * i + 1] * q[3 * i + 1]) / (T * T) - 1.0));
    st(3 * i) += c.lambda[j] * 2.0 * q[3 * i] / (T * T);
    st(3 * i + 1) += c.lambda[j] * 2.0 * q[3 * i + 1] / (T * T);
  }
  c.stationarity = T * st.lpNorm<Eigen::Infinity>();  // in the units of grad (H / T^2) times T
  for (int i = 0; i < 8; ++i)
    if (std::find(lead.begin(), lead.end(), i) == lead.end())
      c.max_other = std::max(c.max_other, std::hypot(q[3 * i], q[3 * i + 1]));
  return c;
}

TEST(RedundantTrace, StationaryPiecesSatisfyTheirKktSystems) {
  const Report& rep = sagging();
  const CdprModel m(calibrated());
  long pieces = 0, checked = 0, margins = 0;
  for (const Arc& a : rep.arcs) {
    if (a.leading.size() >= 3) continue;
    ++pieces;
    EXPECT_GE(a.leading.size(), 1u);
    for (std::size_t k = 0; k < a.vertices.size(); ++k) {
      const Vertex& v = a.vertices[k];
      const PieceCheck c = check_piece_vertex(m, a, v, rep.slice.z, rep.slice.T);
      EXPECT_LE(c.ik, 1e-9) << "piece " << a.id << " vertex " << k;
      EXPECT_LE(c.leading, 1e-9) << "piece " << a.id << " vertex " << k;
      EXPECT_LE(c.stationarity, 1e-7) << "piece " << a.id << " vertex " << k;
      // The other cables at most at T (an event vertex has one at T), every multiplier positive
      // (an event vertex may have one at 0).
      const bool end = k == 0 || k + 1 == a.vertices.size();
      EXPECT_LE(c.max_other, rep.slice.T * (1.0 + (end ? 1e-9 : 0.0))) << "piece " << a.id << " vertex " << k;
      for (double l : c.lambda) {
        if (end)
          EXPECT_GE(l, -1e-9) << "piece " << a.id << " vertex " << k;
        else
          EXPECT_GT(l, 0.0) << "piece " << a.id << " vertex " << k;
      }
      ++checked;
      // On the outer border the margin (Ipopt, from its own start) is T there.
      if (a.border == BorderRole::outer && k % 7 == 3 && margins < 12) {
        EXPECT_NEAR(margin(m, v.x, v.y, rep.slice.z), rep.slice.T, 1e-3 * rep.slice.T)
            << "piece " << a.id << " vertex " << k << " at (" << v.x << ", " << v.y << ")";
        ++margins;
      }
    }
  }
  EXPECT_GT(pieces, 2);
  EXPECT_GT(checked, 20);
  EXPECT_GT(margins, 3);
}

TEST(RedundantTrace, IdealBorderAgreesWithPointwiseLinearProgram) {
  const Report& rep = ideal();
  ASSERT_FALSE(rep.arcs.empty());
  Robot r = calibrated();
  for (Cable& c : r.cables) c.ideal = true;
  const CdprModel m(r);
  const double step = 0.5;  // grid step [m]
  int agree = 0, checked = 0;
  for (double x = -8.0; x <= 8.0; x += step)
    for (double y = -6.0; y <= 6.0; y += step) {
      if (distance_to_arcs(rep, x, y) < step) continue;
      double lp = INFINITY;  // the ideal min-max tension: a linear program (robots/ik.hpp)
      try {
        const std::vector<double> q = ideal_ik(m, Eigen::Vector3d(x, y, rep.slice.z));
        lp = 0.0;
        for (int i = 0; i < 8; ++i) lp = std::max(lp, std::hypot(q[3 * i], q[3 * i + 1]));
      } catch (const PoseOutsideWorkspace&) {
      }
      const bool in_lp = lp <= rep.slice.T;
      EXPECT_EQ(in_lp, in_workspace(rep, x, y)) << "(" << x << ", " << y << "): LP margin " << lp;
      agree += in_lp == in_workspace(rep, x, y);
      ++checked;
    }
  EXPECT_GT(checked, 50);
  EXPECT_EQ(agree, checked);
}

}  // namespace

// The structured second-derivative bound of the extremal moves' systems (per-cable nested duals,
// fixed L0 as constants) against the exact weighted Hessian row sums from nested duals over all
// unknowns, at points of the box: the bound must hold everywhere in it.
template <class S>
void check_move_bound(const S& sys, const std::array<double, S::N>& x0, double rel) {
  constexpr int N = S::N, M = S::M;
  std::array<Interval, N> X;
  std::array<double, N> d;
  for (int k = 0; k < N; ++k) {
    const double r = rel * std::max(std::fabs(x0[k]), 1.0);
    X[k] = Interval(x0[k] - r, x0[k] + r);
    d[k] = std::max(std::fabs(x0[k]), 1.0);
  }
  std::array<double, M> bound;
  sys.hessian_row_bounds(X, d, bound);
  using D1 = Dual<double, N>;
  using D2 = Dual<D1, N>;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    std::array<D2, N> x;
    for (int k = 0; k < N; ++k) {
      const double v = trial == 0 ? x0[k] : x0[k] + u(rng) * rad(X[k]);
      x[k] = D2::variable(D1::variable(v, k), k);
    }
    std::array<D2, M> f;
    sys(x, f);
    for (int r = 0; r < M; ++r) {
      double s = 0.0;
      for (int j = 0; j < N; ++j)
        for (int k = 0; k < N; ++k) s += d[j] * d[k] * std::fabs(f[r].v[j].v[k]);
      EXPECT_LE(s, bound[r] * (1.0 + 1e-12) + 1e-300) << "row " << r << " trial " << trial;
      EXPECT_TRUE(std::isfinite(bound[r]));
    }
  }
}

TEST(RedundantTrace, MoveSystemsStructuredHessianBoundHolds) {
  const CdprModel m(calibrated());
  const IkSolution s = solve_ik(m, Eigen::Vector3d(0.0, 0.0, 2.0));
  ASSERT_EQ(s.q.size(), 24u);
  {  // a move: L0 of cables 1 and 3 fixed, no constraint active (22 x 22)
    catena::workspace::detail::MoveSystem<8, 2, 0> sys;
    sys.model = &m;
    sys.C = Eigen::Vector3d(0.0, 0.0, 2.0);
    sys.fixed = {0, 2};
    sys.L0 = {s.q[2], s.q[8]};
    check_move_bound(sys, sys.reduce(s.q.data()), 1e-3);
  }
  {  // landing on a tension bound with one L0 fixed, x free (24 x 24)
    catena::workspace::detail::MoveSystem<8, 1, 1> sys;
    sys.model = &m;
    sys.C = Eigen::Vector3d(0.0, 0.0, 2.0);
    sys.free_axis = 0;
    sys.fixed = {4};
    sys.L0 = {s.q[14]};
    sys.limits = {Limit{LimitKind::tension_b, 1, 470.0}};
    check_move_bound(sys, sys.reduce(s.q.data(), 0.0), 1e-3);
  }
}

// The tracer's certified steps test the arc system with balanced rows (RowScaled): its bound
// must hold for the scaled rows too, and the weights must be powers of two that actually differ
// (one catenary row is far more curved than the equilibrium rows). Its zeros are the system's:
// each row is the system's row times its weight.
TEST(RedundantTrace, BalancedRowsKeepTheZerosAndTheHessianBound) {
  const CdprModel m(calibrated());
  const IkSolution s = solve_ik(m, Eigen::Vector3d(0.0, 0.0, 2.0));
  ASSERT_EQ(s.q.size(), 24u);
  const std::array<Limit, 3> lim = {Limit{LimitKind::tension_b, 1, 470.0}, Limit{LimitKind::tension_b, 5, 470.0},
                                    Limit{LimitKind::tension_b, 6, 470.0}};
  const BorderSystem<8, 3> arc(m, lim, Eigen::Vector3d(0.0, 0.0, 2.0), 0);
  std::array<double, 25> z;
  std::copy(s.q.begin(), s.q.end(), z.begin());
  z[24] = 0.0;
  std::vector<double> scale(25);
  for (int k = 0; k < 25; ++k) scale[k] = std::max(std::fabs(z[k]), k % 3 == 2 || k == 24 ? 1.0 : 10.0);
  const auto balanced = catena::workspace::detail::balance_rows(arc, z, scale);
  double lo = INFINITY, hi = 0.0;
  for (double e : balanced.e) {
    EXPECT_GT(e, 0.0);
    EXPECT_EQ(e, std::exp2(std::round(std::log2(e)))) << "a power of two";
    lo = std::min(lo, e);
    hi = std::max(hi, e);
  }
  EXPECT_GE(hi / lo, 8.0);
  const auto f = evaluate(arc, z), g = evaluate(balanced, z);
  for (int r = 0; r < 25; ++r) EXPECT_EQ(g[r], f[r] * balanced.e[r]) << "row " << r;
  check_move_bound(balanced, z, 1e-3);
  catena::workspace::detail::MoveSystem<8, 2, 0> move;
  move.model = &m;
  move.C = Eigen::Vector3d(0.0, 0.0, 2.0);
  move.fixed = {0, 2};
  move.L0 = {s.q[2], s.q[8]};
  const auto x = move.reduce(s.q.data());
  std::vector<double> sx;
  for (double v : x) sx.push_back(std::max(std::fabs(v), 1.0));
  check_move_bound(catena::workspace::detail::balance_rows(move, x, sx), x, 1e-3);
}

// The arc's Kantorovich test with the structured enclosure (redundant_systems.hpp: each cable's
// terms in Dual<Interval, 4>) against the generic one (Dual<Interval, 25> over every unknown):
// the same f and J over a point and over a box, and the same test constants. Plain hides the
// system's type, so that kantorovich() takes the generic enclosure for it.
template <class S>
struct Plain {
  static constexpr int N = S::N, M = S::M;
  S sys;
  template <class T>
  void operator()(const std::array<T, N>& x, std::array<T, M>& f) const {
    sys(x, f);
  }
  void hessian_row_bounds(const std::array<Interval, N>& X, const std::array<double, N>& d,
                          std::array<double, M>& out) const {
    sys.hessian_row_bounds(X, d, out);
  }
};

TEST(RedundantTrace, StructuredArcEnclosureIsTheGenericOne) {
  const CdprModel m(calibrated());
  const IkSolution s = solve_ik(m, Eigen::Vector3d(0.3, -0.2, 2.0));
  ASSERT_EQ(s.q.size(), 24u);
  const std::array<Limit, 3> lim = {Limit{LimitKind::tension_b, 2, 470.0}, Limit{LimitKind::tension_b, 4, 470.0},
                                    Limit{LimitKind::tension_b, 7, 470.0}};
  for (int axis : {0, 1}) {
    const BorderSystem<8, 3> arc(m, lim, Eigen::Vector3d(0.3, -0.2, 2.0), axis);
    std::array<double, 25> z;
    std::copy(s.q.begin(), s.q.end(), z.begin());
    z[24] = axis == 0 ? 0.3 : -0.2;
    std::vector<double> scale(25);
    for (int k = 0; k < 25; ++k) scale[k] = std::max(std::fabs(z[k]), k % 3 == 2 || k == 24 ? 1.0 : 10.0);
    const auto balanced = catena::workspace::detail::balance_rows(arc, z, scale);
    using Balanced = std::remove_cvref_t<decltype(balanced)>;
    const ScaledSystem<Balanced> g(balanced, scale);
    std::array<double, 25> z0;
    for (int k = 0; k < 25; ++k) z0[k] = z[k] / g.d[k];
    for (double rel : {0.0, 1e-4}) {
      Box<Interval, 25> Z;
      for (int k = 0; k < 25; ++k) Z[k] = Interval(z0[k] - rel * std::fabs(z0[k]), z0[k] + rel * std::fabs(z0[k]));
      Box<Interval, 25> f1, f2;
      IMat<Interval, 25, 25> J1, J2;
      catena::enclose_with_jacobian(g, Z, f1, J1);                       // generic
      catena::workspace::detail::enclose_with_jacobian(g, Z, f2, J2);  // structured
      long nonzero = 0;
      for (int i = 0; i < 25; ++i) {
        EXPECT_EQ(f1[i].lo(), f2[i].lo()) << "row " << i;
        EXPECT_EQ(f1[i].hi(), f2[i].hi()) << "row " << i;
        for (int c = 0; c < 25; ++c) {
          EXPECT_EQ(J1[i][c].lo(), J2[i][c].lo()) << "J(" << i << ", " << c << ")";
          EXPECT_EQ(J1[i][c].hi(), J2[i][c].hi()) << "J(" << i << ", " << c << ")";
          nonzero += J1[i][c].lo() != 0.0 || J1[i][c].hi() != 0.0;
        }
      }
      EXPECT_GT(nonzero, 100);  // 16 cable rows x 4, 6 equilibrium rows x 25, 3 limit rows x 2
    }
    KantorovichOptions ko;
    ko.scale = scale;
    ko.widen_uniqueness = false;
    const KantorovichResult a = kantorovich(balanced, z, ko);
    const KantorovichResult b = kantorovich(Plain<Balanced>{balanced}, z, ko);
    EXPECT_EQ(a.status, b.status);
    EXPECT_EQ(a.beta, b.beta);
    EXPECT_EQ(a.eta, b.eta);
    EXPECT_EQ(a.gamma, b.gamma);
    EXPECT_EQ(a.h, b.h);
    EXPECT_EQ(a.r0, b.r0);
  }
}

// Issue 7, the event points of the stationary pieces. Where a piece starts (a split point of an
// arc, a multiplier vanishing or a cable reaching T on another piece) and where it stops at a
// multiplier or a cable at T, its vertex is a regular zero of the piece's KktEvent system (x and
// y free; robots/kkt_systems.hpp): Krawczyk proves it there (the certified tracer marks such a
// vertex certified only so), and refuses the same vertex with the event of another cable.
template <int k>
bool event_proven(const CdprModel& m, const Arc& a, const Vertex& v, double z, double T, int zero, int extra_cable) {
  KktFamily<8, k> fam;
  fam.model = &m;
  fam.z = z;
  fam.scale = T;
  for (int j = 0; j < k; ++j) {
    fam.limits[j] = limit_of(a.leading[j], T);
    fam.sign[j] = 1.0;
  }
  KktEvent<8, k> ev;
  ev.fam = fam;
  ev.zero = zero;
  if (zero < 0) ev.extra = Limit{LimitKind::tension_b, extra_cable - 1, T};
  std::array<double, KktFamily<8, k>::N> u{};
  for (int c = 0, j = 0; c < KktFamily<8, k>::N; ++c)
    u[c] = c == KktFamily<8, k>::X ? v.x : c == KktFamily<8, k>::Y ? v.y : v.q[j++];
  return verify_root<Interval>(ev, u).certified();
}

bool event_proven(const CdprModel& m, const Arc& a, const Vertex& v, double z, double T, int zero, int extra_cable) {
  return a.leading.size() == 1 ? event_proven<1>(m, a, v, z, T, zero, extra_cable)
                               : event_proven<2>(m, a, v, z, T, zero, extra_cable);
}

// The cable named in a piece's start, "... (cable c)" or "cable c at T ...", 0 when none.
int cable_in(const std::string& s) {
  const std::size_t p = s.find("cable ");
  return p == std::string::npos ? 0 : std::atoi(s.c_str() + p + 6);
}

TEST(RedundantTrace, StationaryPieceEventsAreProvenOnTheirEventSystems) {
  const Report& rep = sagging();
  const CdprModel m(calibrated());
  const double z = rep.slice.z, T = rep.slice.T;
  long proven = 0, refused = 0;
  for (const Arc& a : rep.arcs) {
    const int k = int(a.leading.size());
    if (k >= 3 || a.vertices.size() < 2) continue;
    auto index_of = [&](int cable) {
      for (int j = 0; j < k; ++j)
        if (a.leading[j].cable == cable) return j;
      return -1;
    };
    auto other_cable = [&](int cable) {  // a tension cable neither leading nor `cable`
      for (int c = 1; c <= 8; ++c)
        if (c != cable && index_of(c) < 0) return c;
      return 0;
    };
    // The start: a constraint that left (split, multiplier: now at T) or one that joined (its
    // multiplier 0).
    const int c0 = cable_in(a.start);
    if (c0 > 0) {
      const bool joined = a.start.rfind("cable ", 0) == 0;
      const int zero = joined ? index_of(c0) : -1;
      EXPECT_TRUE(event_proven(m, a, a.vertices.front(), z, T, zero, c0)) << "piece " << a.id << ": " << a.start;
      ++proven;
      if (!joined) {
        EXPECT_FALSE(event_proven(m, a, a.vertices.front(), z, T, -1, other_cable(c0))) << "piece " << a.id;
        ++refused;
      }
    }
    // The stop: a multiplier at 0 (the smallest) or a cable at T.
    const Vertex& last = a.vertices.back();
    if (a.stop_forward.kind == StopKind::multiplier) {
      int j0 = 0;
      double l0 = 1.0;
      for (int j = 1; j < k; ++j) l0 -= last.q[24 + 22 + j - 1];
      double best = std::fabs(l0);
      for (int j = 1; j < k; ++j)
        if (std::fabs(last.q[24 + 22 + j - 1]) < best) best = std::fabs(last.q[24 + 22 + j - 1]), j0 = j;
      EXPECT_TRUE(event_proven(m, a, last, z, T, j0, 0)) << "piece " << a.id << " stops at a multiplier";
      ++proven;
    } else if (a.stop_forward.kind == StopKind::cable_at_T) {
      const int c = a.stop_forward.cable;
      EXPECT_TRUE(event_proven(m, a, last, z, T, -1, c)) << "piece " << a.id << ": " << to_string(a.stop_forward);
      EXPECT_FALSE(event_proven(m, a, last, z, T, -1, other_cable(c))) << "piece " << a.id;
      ++proven;
      ++refused;
    }
  }
  EXPECT_GT(proven, 10);
  EXPECT_GT(refused, 5);
}

// The certified steps weigh the arc's rows from double second derivatives (balance_rows): the
// powers of two must be the interval ones (balance_rows_interval, the definition), here at the
// vertices of the float COGIRO trace's arcs, with either coordinate free.
TEST(RedundantTrace, ArcRowWeightsFromDoublesAreTheIntervalOnes) {
  const Report& rep = sagging();
  const CdprModel m(calibrated());
  long rows = 0;
  for (const Arc& a : rep.arcs) {
    if (a.leading.size() != 3) continue;
    std::array<Limit, 3> lim;
    for (int j = 0; j < 3; ++j) lim[j] = limit_of(a.leading[j], rep.slice.T);
    for (std::size_t k = 0; k < a.vertices.size(); k += 7) {
      const Vertex& v = a.vertices[k];
      for (int axis : {0, 1}) {
        const BorderSystem<8, 3> sys(m, lim, Eigen::Vector3d(v.x, v.y, rep.slice.z), axis);
        std::array<double, 25> z;
        std::copy(v.q.begin(), v.q.begin() + 24, z.begin());
        z[24] = axis == 0 ? v.x : v.y;
        std::vector<double> scale(25);
        for (int c = 0; c < 25; ++c) scale[c] = std::max(std::fabs(z[c]), c % 3 == 2 || c == 24 ? 1.0 : 10.0);
        const auto fast = catena::workspace::detail::balance_rows(sys, z, scale);
        const auto exact = catena::workspace::detail::balance_rows_interval(sys, z, scale);
        for (int r = 0; r < 25; ++r) EXPECT_EQ(fast.e[r], exact.e[r]) << "arc " << a.id << " vertex " << k << " row " << r;
        rows += 25;
      }
    }
  }
  EXPECT_GT(rows, 2000);
}
