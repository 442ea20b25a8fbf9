// The paving's search (pave.hpp): a quadtree over the window, each cell decided by the proofs
// verify runs again (verify/cell_proof.hpp), on a certificate built here: the parametric Krawczyk
// test and admissible_over for inside cells, the bounds of robots/force_bound.hpp for outside ones.
//
// Per cell, in order:
//  1. outside: a cable that cannot reach, or a wrench direction (the parent's, else one found at
//     the cell's centre by pave/equilibrium_direction.hpp) that excludes every force system;
//  2. inside: each IK solution known near the cell (the parent's, predicted along its slope and
//     curvature, or else the ideal-cable start) is refined by Newton at the centre; an admissible one
//     gets the chord of its slope du/dp = -J_u^-1 J_p and curvature (J_u d2u/dp2 = -F_ww[w', w'],
//     w' = (du/dp, 1)) and the smallest radius Krawczyk's operator admits over the whole cell;
//  3. otherwise the cell is split in four, down to the minimal cell size. A small cell whose
//     centre has no admissible solution nearby, and that the relaxation does not exclude at its
//     centre, is left undecided (no_solution) rather than split: neither test would decide its
//     quarters. This saves time only; it never decides a cell.
// The start pose's IK solutions (certified enumeration) seed the first grid, propagated from cell
// to cell by Newton along the slopes; the ideal-cable start seeds a cell that none reaches.
// Cells of one level are decided in parallel; each decision depends only on the cell and what its
// parent passed down, so the paving does not depend on the thread count.
#include "catena/pave/pave.hpp"

#include <omp.h>

#include <Eigen/LU>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <stdexcept>

#include "catena/pave/equilibrium_direction.hpp"
#include "catena/report/slice_constraints.hpp"
#include "catena/robots/force_bound.hpp"
#include "catena/robots/ik_enumeration.hpp"
#include "catena/robots/systems.hpp"
#include "catena/solvers/linear.hpp"
#include "catena/solvers/newton.hpp"
#include "catena/solvers/parametric_krawczyk.hpp"
#include "catena/verify/cell_proof.hpp"

namespace catena::pave {

namespace {

using workspace::Cell;
using workspace::CellKind;
using workspace::Paving;
using workspace::UndecidedReason;

constexpr int n = 6;
constexpr int M = 3 * n;
using U = std::array<double, M>;
using Slope = std::array<std::array<double, 2>, M>;
using Curv = Curvature<M, 2>;
using Direction = std::array<double, 6>;

// The first grid's cells are at most this wide [m]; the quadtree halves them.
constexpr double kGridCell = 0.5;
// Below this many minimal cells a cell with nothing to prove is no longer split.
constexpr double kGiveUpCells = 16.0;

struct Node {
  Cell cell;
  std::vector<U> seeds;            // IK unknowns near the cell's centre
  std::optional<Direction> dir;    // a direction that excluded the parent's centre
};

struct Decision {
  Cell cell;                       // decided, or undecided
  bool split = false;
  std::vector<U> solutions;        // IK solutions at the centre, with their slopes
  std::vector<Slope> slopes;
  std::vector<Curv> curvatures;
  std::optional<Direction> dir;
  // Time spent on the cell by the outside tests and by the rest (the inside test, mostly).
  std::optional<std::chrono::steady_clock::time_point> inside_start;
  double outside_seconds = 0.0, inside_seconds = 0.0;
};

class Paver {
 public:
  Paver(const CdprModel& model, const workspace::Slice& slice, const PavingOptions& opt)
      : model_(model), slice_(slice), opt_(opt), cons_(workspace::slice_constraints(slice, model.n())),
        fam_(model, slice.z, {}, {}) {}

  // Newton on the IK at (x, y) from u; the solution when it converges with Fx_i, L0_i > 0.
  std::optional<U> solve_at(double x, double y, U u) const {
    const IkFixedSystem<n, 0> ik(model_, Eigen::Vector3d(x, y, slice_.z), {}, {});
    NewtonOptions o;
    o.damped = true;
    o.max_iterations = 40;
    const NewtonResult r = newton(ik, u, o);
    if (!r.converged || !(r.residual <= 1e-9)) return std::nullopt;
    for (int i = 0; i < n; ++i)
      if (!(u[3 * i] > 0.0 && u[3 * i + 2] > 0.0)) return std::nullopt;
    return u;
  }

  // The family's Jacobian (M x (M + 2)) at (u, x, y).
  Eigen::Matrix<double, M, M + 2> jacobian_at(double x, double y, const U& u) const {
    std::array<double, M + 2> w;
    std::copy(u.begin(), u.end(), w.begin());
    w[M] = x;
    w[M + 1] = y;
    Eigen::Matrix<double, M, 1> f;
    Eigen::Matrix<double, M, M + 2> J;
    evaluate_with_jacobian(fam_, w, f, J);
    return J;
  }

  // du/dp = -J_u^-1 J_p at (u, x, y).
  std::optional<Slope> slope_at(double x, double y, const U& u) const {
    const Eigen::Matrix<double, M, M + 2> J = jacobian_at(x, y, u);
    const Eigen::Matrix<double, M, M> Ju = J.template leftCols<M>();
    Eigen::FullPivLU<Eigen::Matrix<double, M, M>> lu(Ju);
    if (!lu.isInvertible()) return std::nullopt;
    const Eigen::Matrix<double, M, 2> D = -lu.solve(J.template rightCols<2>());
    if (!D.allFinite()) return std::nullopt;
    Slope G;
    for (int i = 0; i < M; ++i) G[i] = {D(i, 0), D(i, 1)};
    return G;
  }

  // d2u/dp2 at (u, x, y) along the slope G: J_u H_jk = -F_ww[w'_j, w'_k], w'_j = (G_j, e_j).
  Curv curvature_at(double x, double y, const U& u, const Slope& G) const {
    using D1 = Dual<double, 2>;
    using D2 = Dual<D1, 2>;
    std::array<D2, M + 2> w;
    for (int i = 0; i < M + 2; ++i) {
      D1 inner(i < M ? u[i] : (i == M ? x : y));
      for (int j = 0; j < 2; ++j) inner.v[j] = i < M ? G[i][j] : double(i - M == j);
      w[i] = D2(inner);
      for (int j = 0; j < 2; ++j) w[i].v[j] = D1(inner.v[j]);
    }
    std::array<D2, M> f;
    fam_(w, f);
    const Eigen::PartialPivLU<Eigen::Matrix<double, M, M>> lu(jacobian_at(x, y, u).template leftCols<M>());
    Curv H{};
    for (const auto& [j, k] : {std::pair{0, 0}, {0, 1}, {1, 1}}) {
      Eigen::Matrix<double, M, 1> r;
      for (int i = 0; i < M; ++i) r(i) = -f[i].v[j].v[k];
      const Eigen::Matrix<double, M, 1> h = lu.solve(r);
      for (int i = 0; i < M; ++i) H[i][sym_index<2>(j, k)] = std::isfinite(h(i)) ? h(i) : 0.0;
    }
    return H;
  }

  // The smallest margin of u against the slice's constraints (> 0: admissible, in floating point).
  double margin(const U& u) const {
    double m = std::numeric_limits<double>::infinity();
    const double Lb = verify::length_bound(slice_);
    for (int i = 0; i < n; ++i) m = std::min({m, u[3 * i] / slice_.T, 1.0 - u[3 * i + 2] / Lb});
    for (const auto& c : cons_) m = std::min(m, -c.sign * model_.limit_residual(c.lim, u.data()));
    return m;
  }

  static U predict(const U& u, const Slope& G, const Curv& H, double dx, double dy) {
    U v;
    for (int i = 0; i < M; ++i)
      v[i] = u[i] + G[i][0] * dx + G[i][1] * dy + 0.5 * H[i][0] * dx * dx + H[i][1] * dx * dy + 0.5 * H[i][2] * dy * dy;
    return v;
  }

  static bool same(const U& a, const U& b) {
    for (int i = 0; i < M; ++i)
      if (std::fabs(a[i] - b[i]) > 1e-6 * (1.0 + std::fabs(a[i]))) return false;
    return true;
  }

  // The IK solutions at the cell's centre reached from the seeds, or else from the ideal-cable start.
  void centre_solutions(const Cell& c, const std::vector<U>& seeds, std::vector<U>& out) const {
    const auto p = verify::cell_centre(c);
    auto add = [&](const std::optional<U>& u) {
      if (!u) return;
      for (const U& v : out)
        if (same(v, *u)) return;
      out.push_back(*u);
    };
    for (const U& s : seeds) add(solve_at(p[0], p[1], s));
    if (!out.empty()) return;
    if (const auto q = workspace::float_ik(model_, p[0], p[1], slice_.z)) add(solve_at(p[0], p[1], *q));
  }

  // An inside certificate for the cell from the solution u at its centre, when one is proven.
  std::optional<workspace::InsideCertificate> inside(const Cell& c, const U& u, const Slope& G, const Curv& H) const {
    const auto p0 = verify::cell_centre(c);
    const Box<Interval, 2> Pb = {Interval(c.x0, c.x1), Interval(c.y0, c.y1)};
    U R;
    for (int i = 0; i < M; ++i) R[i] = 1e-12 * (1.0 + std::fabs(u[i]));
    // Y, |Y Phi| and I - Y Jc do not depend on R: computed once for the search of R.
    const auto prep =
        parametric_prepare<Interval, IkSliceFamily<n, 0>, 2>(fam_, u, G, H, p0, Pb, verify::kResidualSplits);
    if (prep.outcome != ParametricOutcome::certified) return std::nullopt;
    for (int it = 0; it < 8; ++it) {
      const auto cert = parametric_test(fam_, prep, R);
      if (cert.outcome == ParametricOutcome::certified) {
        workspace::InsideCertificate ic;
        ic.u.assign(u.begin(), u.end());
        for (int i = 0; i < M; ++i) {
          ic.du_dx.push_back(G[i][0]);
          ic.du_dy.push_back(G[i][1]);
          ic.du_dxx.push_back(H[i][0]);
          ic.du_dxy.push_back(H[i][1]);
          ic.du_dyy.push_back(H[i][2]);
        }
        ic.radius.assign(R.begin(), R.end());
        const auto s = determinant_sign<M>(cert.Y);
        if (!s) return std::nullopt;
        ic.sheet = *s;
        // The constraints over the zeros' enclosure: verify's own check, on this test's enclosure.
        const std::array<Interval, 3 * n> q = fam_.ik.expand(cert.enclosure);
        if (!verify::admissible_over(model_, slice_, cons_, q.data()).proven) return std::nullopt;
        return ic;
      }
      if (cert.outcome != ParametricOutcome::no_contraction) return std::nullopt;
      // The smallest R that b < R allows for this C: R = (I - |C|)^-1 |Y Phi|, with a margin;
      // C grows with R (U widens), hence the iteration. None when |C| does not contract.
      const Eigen::Matrix<double, M, M> A = Eigen::Matrix<double, M, M>::Identity() - cert.Cmag;
      Eigen::Matrix<double, M, 1> yphi;
      for (int i = 0; i < M; ++i) yphi(i) = cert.yphi[i];
      const Eigen::Matrix<double, M, 1> Rn = A.partialPivLu().solve(yphi);
      if (!Rn.allFinite() || !(Rn.array() >= 0.0).all()) return std::nullopt;
      for (int i = 0; i < M; ++i) {
        R[i] = 1.5 * Rn(i) + 1e-13 * (1.0 + std::fabs(u[i]));
        if (!(R[i] < 0.2 * (1.0 + std::fabs(u[i])))) return std::nullopt;
      }
    }
    return std::nullopt;
  }

  Decision decide(const Node& node) const {
    const auto t0 = std::chrono::steady_clock::now();
    Decision d = decide_cell(node);
    const auto t1 = std::chrono::steady_clock::now();
    const auto ti = d.inside_start.value_or(t1);
    d.outside_seconds = std::chrono::duration<double>(ti - t0).count();
    d.inside_seconds = std::chrono::duration<double>(t1 - ti).count();
    return d;
  }

  Decision decide_cell(const Node& node) const {
    Decision d;
    d.cell = node.cell;
    Cell& c = d.cell;
    const Interval X(c.x0, c.x1), Y(c.y0, c.y1);
    const auto p = verify::cell_centre(c);
    const bool at_A = slice_.tension == workspace::TensionForm::A;
    const double side = std::max(c.x1 - c.x0, c.y1 - c.y0);
    const bool small = side <= kGiveUpCells * opt_.min_cell;

    // 1. outside
    for (int i = 0; i < n; ++i)
      if (cable_cannot_reach(model_, i, X, Y, slice_.z, slice_.T, verify::length_bound(slice_))) {
        c.kind = CellKind::outside;
        c.outside.reason = workspace::OutsideReason::length;
        c.outside.cable = i + 1;
        return d;
      }
    auto excludes = [&](const Direction& y) {
      return equilibrium_bound(model_, X, Y, slice_.z, slice_.T, at_A, y) < 0.0;
    };
    std::optional<Direction> dir;
    if (node.dir && excludes(*node.dir)) dir = node.dir;
    if (!dir) {
      d.dir = equilibrium_direction(model_, p[0], p[1], slice_.z, slice_.T, at_A);
      if (d.dir && excludes(*d.dir)) dir = d.dir;
    } else {
      d.dir = dir;
    }
    if (dir) {
      c.kind = CellKind::outside;
      c.outside.reason = workspace::OutsideReason::equilibrium;
      c.outside.y = *dir;
      return d;
    }

    // 2. inside
    d.inside_start = std::chrono::steady_clock::now();
    std::vector<U> sols;
    centre_solutions(c, node.seeds, sols);
    bool hopeful = false;  // some solution may be admissible somewhere in the cell
    for (const U& u : sols) {
      const auto G = slope_at(p[0], p[1], u);
      if (!G) continue;
      const Curv H = curvature_at(p[0], p[1], u, *G);
      d.solutions.push_back(u);
      d.slopes.push_back(*G);
      d.curvatures.push_back(H);
      const double hx = 0.5 * (c.x1 - c.x0), hy = 0.5 * (c.y1 - c.y0);
      for (double sx : {-1.0, 0.0, 1.0})
        for (double sy : {-1.0, 0.0, 1.0})
          if (margin(predict(u, *G, H, sx * hx, sy * hy)) > -0.01) hopeful = true;
      if (!(margin(u) > 0.0)) continue;
      if (auto ic = inside(c, u, *G, H)) {
        c.kind = CellKind::inside;
        c.inside = std::move(*ic);
        return d;
      }
    }

    // 3. split, or leave undecided
    c.kind = CellKind::undecided;
    if (small && !hopeful && !d.dir) {
      c.undecided = UndecidedReason::no_solution;
      return d;
    }
    if (0.5 * side >= opt_.min_cell) {
      d.split = true;
      return d;
    }
    c.undecided = UndecidedReason::min_cell;
    return d;
  }

  const workspace::Slice& slice() const { return slice_; }

 private:
  const CdprModel& model_;
  workspace::Slice slice_;
  PavingOptions opt_;
  std::vector<workspace::SliceConstraint> cons_;
  IkSliceFamily<n, 0> fam_;
};

std::vector<double> grid(double a, double b, int k) {
  std::vector<double> g(k + 1);
  for (int i = 0; i <= k; ++i) g[i] = a + (b - a) * (double(i) / k);
  g[k] = b;
  return g;
}

// The first grid, each cell seeded: the start pose's solutions in its cell, then cell to cell
// (breadth first) by Newton from the neighbours' solutions along their slopes.
std::vector<Node> first_grid(const Paver& pv, const std::array<double, 4>& w, const std::vector<U>& start) {
  const int nx = std::max(1, int(std::ceil((w[1] - w[0]) / kGridCell)));
  const int ny = std::max(1, int(std::ceil((w[3] - w[2]) / kGridCell)));
  const auto gx = grid(w[0], w[1], nx), gy = grid(w[2], w[3], ny);
  std::vector<Node> nodes(std::size_t(nx) * ny);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      Cell& c = nodes[std::size_t(j) * nx + i].cell;
      c.x0 = gx[i];
      c.x1 = gx[i + 1];
      c.y0 = gy[j];
      c.y1 = gy[j + 1];
    }
  const double sx = pv.slice().start_x, sy = pv.slice().start_y;
  int i0 = int(std::upper_bound(gx.begin(), gx.end(), sx) - gx.begin()) - 1;
  int j0 = int(std::upper_bound(gy.begin(), gy.end(), sy) - gy.begin()) - 1;
  if (i0 < 0 || i0 >= nx || j0 < 0 || j0 >= ny) return nodes;  // the start lies outside the window
  // Solutions at the centres, with slopes, found so far.
  struct Known {
    U u;
    Slope G;
    Curv H;
  };
  std::vector<std::vector<Known>> at(nodes.size());
  std::vector<char> seen(nodes.size(), 0);
  std::deque<int> queue;
  auto solve_cell = [&](int idx, const std::vector<U>& seeds) {
    std::vector<U> sols;
    pv.centre_solutions(nodes[idx].cell, seeds, sols);
    const auto p = verify::cell_centre(nodes[idx].cell);
    for (const U& u : sols)
      if (const auto G = pv.slope_at(p[0], p[1], u)) at[idx].push_back({u, *G, pv.curvature_at(p[0], p[1], u, *G)});
  };
  const int s0 = j0 * nx + i0;
  {
    std::vector<U> seeds;
    const auto p = verify::cell_centre(nodes[s0].cell);
    for (const U& u : start) {
      // From the start pose to the centre in a few Newton continuation steps.
      U v = u;
      bool ok = true;
      for (int k = 1; k <= 4 && ok; ++k) {
        const double t = k / 4.0;
        const auto r = pv.solve_at(sx + t * (p[0] - sx), sy + t * (p[1] - sy), v);
        if (r) v = *r; else ok = false;
      }
      if (ok) seeds.push_back(v);
    }
    solve_cell(s0, seeds);
  }
  seen[s0] = 1;
  queue.push_back(s0);
  while (!queue.empty()) {
    const int idx = queue.front();
    queue.pop_front();
    const int i = idx % nx, j = idx / nx;
    const auto p = verify::cell_centre(nodes[idx].cell);
    for (const auto& [di, dj] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
      const int a = i + di, b = j + dj;
      if (a < 0 || a >= nx || b < 0 || b >= ny) continue;
      const int nb = b * nx + a;
      if (seen[nb]) continue;
      seen[nb] = 1;
      const auto q = verify::cell_centre(nodes[nb].cell);
      std::vector<U> seeds;
      for (const auto& k : at[idx]) seeds.push_back(Paver::predict(k.u, k.G, k.H, q[0] - p[0], q[1] - p[1]));
      solve_cell(nb, seeds);
      queue.push_back(nb);
    }
  }
  for (std::size_t k = 0; k < nodes.size(); ++k)
    for (const auto& s : at[k]) nodes[k].seeds.push_back(s.u);
  return nodes;
}

}  // namespace

Paving pave(const Robot& robot, const workspace::TraceOptions& opt, const PavingOptions& po) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  const Robot traced = workspace::traced_robot(robot, opt);
  const CdprModel model(traced, opt.rpy);
  if (model.n() != n) throw std::invalid_argument("catena pave handles robots of 6 cables");
  if (!(po.min_cell > 0.0 && po.min_cell <= 10.0)) throw std::invalid_argument("--min-cell must lie in (0, 10] m");
  if (po.threads < 1 || po.threads > 256) throw std::invalid_argument("--threads must lie in 1..256");
  Paving out;
  out.robot = robot.name;
  out.cables = model.n();
  out.slice = workspace::slice_of(opt, model);
  for (const auto& a : model.A) out.anchors.push_back({a.x(), a.y(), a.z()});
  out.min_cell = po.min_cell;
  if (po.window) {
    const auto& w = *po.window;
    if (!(std::isfinite(w[0]) && std::isfinite(w[1]) && std::isfinite(w[2]) && std::isfinite(w[3]) && w[0] < w[1] &&
          w[2] < w[3]))
      throw std::invalid_argument("--window must be x0,x1,y0,y1 with x0 < x1 and y0 < y1");
    out.window = w;
    out.window_source = workspace::WindowSource::given;
  } else {
    out.window = equilibrium_window(model);
    out.window_source = workspace::WindowSource::derived;
  }
  const Paver pv(model, out.slice, po);
  auto say = [&](const std::string& m) {
    if (po.progress) po.progress("pave", m);
  };

  // Seeds: the start pose's IK solutions, all of them (certified enumeration) for sagging cables.
  std::vector<U> start;
  {
    bool sagging = true;
    for (const auto& c : model.cable) sagging = sagging && !c.ideal;
    if (sagging) {
      IkEnumerationOptions eo;
      eo.L_max = workspace::length_bound(out.slice);
      const IkEnumeration e = enumerate_ik(model, Eigen::Vector3d(out.slice.start_x, out.slice.start_y, opt.z),
                                           out.slice.T, eo);
      for (const auto& s : e.solutions) start.push_back(s.q);
    }
    if (const auto q = workspace::float_ik(model, out.slice.start_x, out.slice.start_y, opt.z)) start.push_back(*q);
  }
  std::vector<Node> level = first_grid(pv, out.window, start);
  const auto t1 = clock::now();
  out.timings["seeds"] = std::chrono::duration<double>(t1 - t0).count();
  say("first grid of " + std::to_string(level.size()) + " cells, " + std::to_string(start.size()) +
      " IK solutions at the start pose");

  long processed = 0;
  int depth = 0;
  bool cancelled = false;
  double outside_seconds = 0.0, inside_seconds = 0.0;  // summed over the cells, all threads
  while (!level.empty()) {
    std::vector<Decision> dec(level.size());
    const long budget = po.max_cells - processed;
    const long todo = std::min<long>(long(level.size()), std::max<long>(budget, 0));
    if (po.cancelled && po.cancelled()) cancelled = true;
    if (!cancelled) {
#pragma omp parallel for schedule(dynamic, 4) num_threads(po.threads)
      for (long k = 0; k < todo; ++k) dec[k] = pv.decide(level[k]);
    }
    std::vector<Node> next;
    long counts[3] = {0, 0, 0};
    for (std::size_t k = 0; k < level.size(); ++k) {
      if (cancelled || long(k) >= todo) {
        Cell c = level[k].cell;
        c.kind = CellKind::undecided;
        c.undecided = cancelled ? UndecidedReason::cancelled : UndecidedReason::max_cells;
        out.cells.push_back(c);
        ++counts[2];
        continue;
      }
      Decision& d = dec[k];
      outside_seconds += d.outside_seconds;
      inside_seconds += d.inside_seconds;
      if (!d.split) {
        ++counts[int(d.cell.kind)];
        out.cells.push_back(std::move(d.cell));
        continue;
      }
      const Cell& c = d.cell;
      const double xm = 0.5 * c.x0 + 0.5 * c.x1, ym = 0.5 * c.y0 + 0.5 * c.y1;
      const auto p = verify::cell_centre(c);
      for (int q = 0; q < 4; ++q) {
        Node child;
        child.cell.x0 = q % 2 ? xm : c.x0;
        child.cell.x1 = q % 2 ? c.x1 : xm;
        child.cell.y0 = q / 2 ? ym : c.y0;
        child.cell.y1 = q / 2 ? c.y1 : ym;
        const auto pc = verify::cell_centre(child.cell);
        for (std::size_t s = 0; s < d.solutions.size(); ++s)
          child.seeds.push_back(
              Paver::predict(d.solutions[s], d.slopes[s], d.curvatures[s], pc[0] - p[0], pc[1] - p[1]));
        child.dir = d.dir;
        next.push_back(std::move(child));
      }
    }
    processed += todo;
    say("level " + std::to_string(depth) + ": " + std::to_string(level.size()) + " cells, " +
        std::to_string(counts[0]) + " inside, " + std::to_string(counts[1]) + " outside, " +
        std::to_string(counts[2]) + " undecided, " + std::to_string(next.size()) + " to split further");
    level = std::move(next);
    ++depth;
  }
  const auto t2 = clock::now();
  out.timings["cells"] = std::chrono::duration<double>(t2 - t1).count();
  out.timings["outside_tests"] = outside_seconds;
  out.timings["inside_tests"] = inside_seconds;
  out.timings["total"] = std::chrono::duration<double>(t2 - t0).count();

  long k_in = 0, k_out = 0, k_und = 0;
  for (const Cell& c : out.cells) {
    switch (c.kind) {
      case CellKind::inside: out.inside_area += c.area(); ++k_in; break;
      case CellKind::outside: out.outside_area += c.area(); ++k_out; break;
      case CellKind::undecided: out.undecided_area += c.area(); ++k_und; break;
    }
  }
  out.counts["cells"] = long(out.cells.size());
  out.counts["cells_inside"] = k_in;
  out.counts["cells_outside"] = k_out;
  out.counts["cells_undecided"] = k_und;
  out.counts["cells_processed"] = processed;
  out.counts["depth"] = depth;
  out.counts["start_solutions"] = long(start.size());
  if (cancelled) out.notes.push_back("cancelled: the cells not processed are undecided (cancelled)");
  if (processed >= po.max_cells) out.notes.push_back("the cell budget ran out: the cells not processed are undecided (max-cells)");
  out.notes.push_back("outside cells are proven by equilibrium with bounded forces (a relaxation): the undecided "
                      "cells between the workspace's border and the relaxation's are not decided by this paving");
  return out;
}

}  // namespace catena::pave
