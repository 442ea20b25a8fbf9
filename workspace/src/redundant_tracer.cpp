// The tracer of section IV (n > 6 cables): extremal moves with fixed unstrained lengths, border
// points with n - 5 leading cables, continuation, end-points, completion, classification, regions.
#include <Eigen/LU>
#include <Eigen/QR>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "catena/robots/ideal.hpp"
#include "catena/robots/ik.hpp"
#include "catena/robots/redundant.hpp"
#include "catena/robots/systems.hpp"
#include "catena/solvers/kantorovich.hpp"
#include "catena/workspace/geometry.hpp"
#include "catena/workspace/redundant.hpp"
#include "catena/workspace/step.hpp"
#include "follow.hpp"
#include "redundant_classify.hpp"
#include "redundant_crossings.hpp"
#include "redundant_kkt.hpp"
#include "trace_setup.hpp"
#include "tracer_base.hpp"
#include "redundant_systems.hpp"

namespace catena::workspace {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }


using detail::Constraint;

// All increasing k-subsets of {0, ..., n - 1}.
template <int k>
std::vector<std::array<int, k>> subsets(int n) {
  std::vector<std::array<int, k>> out;
  std::array<int, k> s{};
  for (int i = 0; i < k; ++i) s[i] = i;
  if constexpr (k == 0) {
    out.push_back(s);
    return out;
  } else {
    while (true) {
      out.push_back(s);
      int i = k - 1;
      while (i >= 0 && s[i] == n - k + i) --i;
      if (i < 0) break;
      ++s[i];
      for (int j = i + 1; j < k; ++j) s[j] = s[j - 1] + 1;
    }
    return out;
  }
}

template <int n>
class RedundantTracer : detail::TracerBase<n, RedundantTracer<n>> {
  using Base = detail::TracerBase<n, RedundantTracer<n>>;
  friend Base;
  using Base::cons_, Base::model_, Base::opt_, Base::rep_, Base::sopt_, Base::tests_;
  using Base::arc_leading_, Base::arc_limits, Base::completion, Base::end_constraints_, Base::leading_name;
  using Base::cables_pull, Base::first_violated, Base::say, Base::violation;

 public:
  static constexpr int Q = 3 * n;
  static constexpr int K = n - 5;  // leading cables of a border arc
  using Qv = std::array<double, Q>;
  using Z = std::array<double, Q + 1>;  // an arc point: q and the free coordinate
  using ArcSys = BorderSystem<n, K>;
  using EndSys = BorderSystem<n, K + 1>;

  RedundantTracer(const Robot& robot, const TraceOptions& opt) : Base(robot, opt) {}

  Report run();

 private:
  using typename Base::Extremal;
  struct Candidate {
    int subset = -1;
    double eps = 0.0;       // the step tried (signed)
    double progress = 0.0;  // |distance| reached along the axis
    int hit = -1;           // the constraint whose bound the step crosses (-1: none)
    double t = 1.0;         // where, as a fraction of the step
  };

  bool inside_except(const double* q, const std::vector<int>& skip, double tol = 1e-9) const {
    if (!cables_pull(q)) return false;
    for (int c = 0; c < int(cons_.size()); ++c)
      if (std::find(skip.begin(), skip.end(), c) == skip.end() && violation(c, q) > tol) return false;
    return true;
  }
  std::vector<double> q_floor(const std::vector<int>& fixed_cables, int extra) const {
    std::vector<double> f;
    for (int i = 0; i < n; ++i) {
      const bool fixed = std::find(fixed_cables.begin(), fixed_cables.end(), i) != fixed_cables.end();
      const int off = fixed_offset();
      if (!(fixed && off == 0)) f.push_back(10.0);
      f.push_back(10.0);
      if (!(fixed && off == 2)) f.push_back(1.0);
    }
    for (int k = 0; k < extra; ++k) f.push_back(1.0);
    return f;
  }
  // The fixed unknown of a move: L0 for sagging cables (the paper's), Fx for ideal ones.
  int fixed_offset() const { return opt_.ideal ? 0 : 2; }
  ArcSys arc_system(const std::vector<int>& lead, int axis, double fixed) const {
    Eigen::Vector3d C(0.0, 0.0, opt_.z);
    C[1 - axis] = fixed;
    return ArcSys(model_, arc_limits(lead), C, axis);
  }

  Qv start_solution();
  template <int a>
  int move(double& p, Qv& q, std::vector<int>& active, int axis, double sign, double fixed, double eps0,
           bool& certified, Z& border);
  void extremal_search(const Qv& q0, int axis, double sign, std::vector<Extremal>& out);
  void trace_arc_from(int branch, const std::vector<int>& lead, const Z& z0, int axis, double fixed,
                      const std::string& start, bool both_ways, P2 dir, int from_end_point);
  double margin_at(double x, double y) const;
  bool inside_witness(double x, double y) const;
  double lower_tensions(const Eigen::Vector3d& C, std::vector<double>& q) const;
  int local_kkt_sign(const std::vector<int>& lead, const Vertex& v) const;
  void split_by_kkt();
  void classify();

  std::vector<std::vector<int>> kkt_;             // per arc, local_kkt_sign at each vertex
  // The last certified move of the extremal search (move<a>): where it started, its fixed
  // cables (subset) and active constraints, the point and tangent there; and the step its test
  // proposes next (0: none).
  struct MoveMemory {
    int a = -1, subset = -1;
    std::vector<int> active;
    int axis = -1;
    double p = 0.0;
    std::vector<double> x, dx;
  } last_move_;
  double next_eps_ = 0.0;
};

using detail::make_vertex;
using detail::q_distance;

template <int n>
typename RedundantTracer<n>::Qv RedundantTracer<n>::start_solution() {
  const Eigen::Vector3d C(opt_.start_x, opt_.start_y, opt_.z);
  std::ostringstream os;
  os.precision(6);
  os << "start pose (" << opt_.start_x << ", " << opt_.start_y << ", " << opt_.z << ") is outside the workspace";
  std::vector<double> q;
  if (opt_.ideal) {
    const auto t = central_ideal_tensions(model_, C, kSlackTension, opt_.T);
    if (!t) {
      os << ": no ideal-cable tensions in [" << kSlackTension << ", " << opt_.T << "] N balance the platform";
      throw std::invalid_argument(os.str());
    }
    q = ideal_q(model_, C, *t);
    rep_.notes.push_back("ideal cables: the start is the most central tension distribution at the start pose");
  } else {
    IkSolution s;
    try {
      s = solve_ik(model_, C);
    } catch (const PoseOutsideWorkspace& e) {
      os << ": " << e.what();
      throw std::invalid_argument(os.str());
    }
    if (s.max_tension > opt_.T) {
      os << ": the smallest largest tension over its IK solutions is " << s.max_tension << " N > T = " << opt_.T
         << " N (Ipopt min-max)";
      throw std::invalid_argument(os.str());
    }
    q = s.q;
    std::ostringstream note;
    note << "start: the IK solution minimising the largest tension (" << s.method << "), " << s.max_tension
         << " N; not certified";
    rep_.notes.push_back(note.str());
    rep_.counts["start_margin_mN"] = long(std::round(1e3 * s.max_tension));
  }
  Qv out;
  std::copy(q.begin(), q.end(), out.begin());
  if (!inside_except(out.data(), {}, 0.0)) {
    os << ": its IK solution violates a constraint";
    throw std::invalid_argument(os.str());
  }
  return out;
}

// One move of the extremal search with a active constraints (n - 6 - a fixed unstrained lengths).
// Returns 0: moved, 1: a constraint became active, 2: a border point (in `border`), -1: no move.
template <int n>
template <int a>
int RedundantTracer<n>::move(double& p, Qv& q, std::vector<int>& active, int axis, double sign, double fixed,
                             double eps0, bool& certified, Z& border) {
  constexpr int k = n - 6 - a;
  using Sys = detail::MoveSystem<n, k, a>;
  using Land = detail::MoveSystem<n, k, a + 1>;
  constexpr int N = Sys::N;
  const auto sets = subsets<k>(n);
  auto base = [&](int s) {
    Sys sys;
    sys.model = &model_;
    sys.fixed = sets[s];
    sys.offset = fixed_offset();
    for (int j = 0; j < k; ++j) sys.L0[j] = q[3 * sets[s][j] + sys.offset];
    for (int j = 0; j < a; ++j) sys.limits[j] = cons_[active[j]].lim;
    return sys;
  };
  auto at = [&](Sys sys, double pp) {
    sys.C = Eigen::Vector3d(0.0, 0.0, opt_.z);
    sys.C[axis] = pp;
    sys.C[1 - axis] = fixed;
    return sys;
  };
  NewtonOptions no{.max_iterations = 30, .step_tolerance = 1e-14};
  // Floating-point trials: how far each set of fixed lengths gets before a bound.
  std::vector<Candidate> trial(sets.size());
#pragma omp parallel for schedule(dynamic) num_threads(opt_.threads) if (opt_.threads > 1)
  for (int s = 0; s < int(sets.size()); ++s) {
    const Sys b = base(s);
    auto make = [&](double pp) { return at(b, pp); };
    const std::array<double, N> x = b.reduce(q.data());
    const auto dx = parameter_derivative(make, p, x);
    if (!dx.allFinite()) continue;
    for (double eps = eps0; eps >= sopt_.eps_min; eps *= 0.5) {
      std::array<double, N> xn;
      for (int i = 0; i < N; ++i) xn[i] = x[i] + sign * eps * dx(i);
      const std::array<double, N> xp = xn;
      if (!newton(make(p + sign * eps), xn, no).converged) continue;
      double dist = 0.0, mv = 0.0;
      for (int i = 0; i < N; ++i) {
        const double d = std::max(std::fabs(x[i]), 1.0);
        dist = std::max(dist, std::fabs(xn[i] - xp[i]) / d);
        mv = std::max(mv, std::fabs(xp[i] - x[i]) / d);
      }
      if (dist > 0.5 * mv + 1e-3) continue;  // a jump to another solution
      const Qv qn = b.expand(xn);
      if (!cables_pull(qn.data())) continue;
      Candidate c;
      c.subset = s;
      c.eps = sign * eps;
      if (auto hit = first_violated(q.data(), qn.data(), active)) {
        c.hit = hit->first;
        c.t = hit->second;
      }
      c.progress = eps * c.t;
      trial[s] = c;
      break;
    }
  }
  std::vector<Candidate> cands;
  for (const Candidate& c : trial)
    if (c.subset >= 0) cands.push_back(c);
  std::sort(cands.begin(), cands.end(), [](const Candidate& u, const Candidate& v) {
    if (u.progress != v.progress) return u.progress > v.progress;
    return u.hit < v.hit;
  });
  for (const Candidate& c : cands) {
    const Sys b = base(c.subset);
    auto make = [&](double pp) { return at(b, pp); };
    const std::array<double, N> x = b.reduce(q.data());
    const auto dx = parameter_derivative(make, p, x);
    if (c.hit < 0) {
      // The largest certified step (Kantorovich) from eps down that keeps every bound.
      const std::vector<int> fx(sets[c.subset].begin(), sets[c.subset].end());
      const std::vector<double> floor = q_floor(fx, 0);
      // After a move with the same fixed cables and active constraints, the Hermite cubic through
      // both points predicts far better than the tangent (moves of a few mm become centimetres).
      const bool warm = last_move_.a == a && last_move_.subset == c.subset && last_move_.active == active &&
                        last_move_.axis == axis && last_move_.p != p && last_move_.x.size() == std::size_t(N);
      std::array<double, N> x0{};
      Eigen::Matrix<double, N, 1> d0 = Eigen::Matrix<double, N, 1>::Zero();
      if (warm)
        for (int i = 0; i < N; ++i) {
          x0[i] = last_move_.x[i];
          d0(i) = last_move_.dx[i];
        }
      for (double eps = c.eps; std::fabs(eps) >= sopt_.eps_min;) {
        double next = 0.0;
        StepResult<N> st;
        if (!opt_.certified)
          st = continuation_step(make, p, x, dx, eps, floor, sopt_);
        else if (warm)
          st = detail::balanced_step(make, p, x, detail::hermite_predictor(last_move_.p, x0, d0, p, x, dx), 4.0, eps,
                                     floor, sopt_, next);
        else
          st = detail::balanced_step(make, p, x, detail::tangent_predictor(x, dx), 2.0, eps, floor, sopt_, next);
        tests_ += st.tests;
        if (!st.ok) break;
        const Qv qn = b.expand(st.z);
        if (inside_except(qn.data(), active, 0.0)) {
          last_move_ = {a, c.subset, active, axis, p, std::vector<double>(x.begin(), x.end()),
                        std::vector<double>(dx.data(), dx.data() + N)};
          q = qn;
          p += st.eps;
          certified = certified && st.certified;
          next_eps_ = next;
          return 0;
        }
        eps = 0.5 * st.eps;
      }
      continue;
    }
    // Land on the bound of constraint c.hit, the moving coordinate free.
    std::array<double, N> xn;
    for (int i = 0; i < N; ++i) xn[i] = x[i] + c.eps * dx(i);
    if (!newton(make(p + c.eps), xn, no).converged) continue;
    Land land;
    land.model = &model_;
    land.C = Eigen::Vector3d(0.0, 0.0, opt_.z);
    land.C[1 - axis] = fixed;
    land.free_axis = axis;
    land.fixed = b.fixed;
    land.L0 = b.L0;
    land.offset = b.offset;
    for (int j = 0; j < a; ++j) land.limits[j] = b.limits[j];
    land.limits[a] = cons_[c.hit].lim;
    std::array<double, Land::N> zl;
    for (int i = 0; i < N; ++i) zl[i] = x[i] + c.t * (xn[i] - x[i]);
    zl[Land::N - 1] = p + c.t * c.eps;
    NewtonOptions nd = no;
    nd.damped = true;
    if (!newton(land, zl, nd).converged) continue;
    const Qv ql = land.expand(zl);
    std::vector<int> act = active;
    act.push_back(c.hit);
    if (!inside_except(ql.data(), act) || std::fabs(zl[Land::N - 1] - p) > 2.0 * std::fabs(c.eps)) continue;
    bool cert = false;
    if (opt_.certified) {
      const std::vector<int> fx(land.fixed.begin(), land.fixed.end());
      KantorovichOptions ko;
      ko.scale = unknown_scale(zl, q_floor(fx, 1));
      cert = kantorovich(land, zl, ko).certified();
      ++tests_;
    }
    certified = certified && cert;
    q = ql;
    p = zl[Land::N - 1];
    active = act;
    if constexpr (a + 1 == K) {
      std::copy(ql.begin(), ql.end(), border.begin());
      border[Q] = p;
      return 2;
    }
    return 1;
  }
  return -1;
}

template <int n>
void RedundantTracer<n>::extremal_search(const Qv& q0, int axis, double sign, std::vector<Extremal>& out) {
  const std::string dir = std::string(axis == 0 ? "x" : "y") + (sign > 0 ? "+" : "-");
  const double fixed = axis == 0 ? opt_.start_y : opt_.start_x;
  double p = axis == 0 ? opt_.start_x : opt_.start_y;
  const double p0 = p;
  Qv q = q0;
  std::vector<int> active;
  bool certified = opt_.certified;
  last_move_ = MoveMemory{};
  double eps = opt_.step * 0.25;
  Z border{};
  int moves = 0;
  while (std::fabs(p - p0) < opt_.range) {
    const double p_before = p;
    int r = -1;
    next_eps_ = 0.0;
    if (active.size() == 0) r = move<0>(p, q, active, axis, sign, fixed, eps, certified, border);
    if constexpr (n - 6 >= 1)
      if (active.size() == 1) r = move<1>(p, q, active, axis, sign, fixed, eps, certified, border);
    if constexpr (n - 6 >= 2)
      if (active.size() == 2) r = move<2>(p, q, active, axis, sign, fixed, eps, certified, border);
    ++moves;
    if (r < 0) {
      rep_.notes.push_back("extremal search " + dir + ": no move with any set of fixed lengths at " +
                           (axis == 0 ? "x = " : "y = ") + std::to_string(p) + " (singular?) with " +
                           std::to_string(active.size()) + " cables at their bound");
      rep_.singular_points.push_back({int(rep_.singular_points.size()), 0, axis == 0 ? p : fixed, axis == 0 ? fixed : p,
                                      std::vector<double>(q.begin(), q.end()), "extremal search " + dir, false});
      return;
    }
    if (r == 1)
      say("extremal", dir + ": " + to_string(cons_[active.back()].lead.kind) + " " + std::to_string(cons_[active.back()].lead.cable) +
                          " reaches its bound at " + (axis == 0 ? "x = " : "y = ") + std::to_string(p));
    if (r == 2) {
      std::vector<int> lead = active;
      std::sort(lead.begin(), lead.end());
      // The border point solves the arc system (IK + leading constraints, moving coordinate free).
      const ArcSys sys = arc_system(lead, axis, fixed);
      Z z = border;
      NewtonOptions no;
      no.damped = true;
      newton(sys, z, no);
      bool cert = false;
      if (opt_.certified) {
        KantorovichOptions ko;
        ko.scale = unknown_scale(z, q_floor({}, 1));
        cert = kantorovich(sys, z, ko).certified();
        ++tests_;
      }
      say("extremal", dir + ": border point (" + leading_name(lead) + ") at " + (axis == 0 ? "x = " : "y = ") +
                          std::to_string(z[Q]) + " after " + std::to_string(moves) + " moves" + (cert ? ", certified" : ""));
      out.push_back({0, lead, z, axis, fixed, dir, cert && certified});
      return;
    }
    const double moved = std::fabs(p - p_before);
    // After a certified step, the step its test proposes; else twice the distance moved.
    eps = std::min(std::max(r == 0 && next_eps_ > 0.0 ? next_eps_ : 2.0 * moved, 4.0 * sopt_.eps_min), opt_.step);
  }
  rep_.notes.push_back("extremal search " + dir + " left the search range without reaching the border");
}

template <int n>
void RedundantTracer<n>::trace_arc_from(int branch, const std::vector<int>& lead, const Z& z0, int axis, double fixed,
                                        const std::string& start, bool both_ways, P2 dir, int from_end_point) {
  Arc arc;
  arc.id = int(rep_.arcs.size());
  arc.branch = branch;
  arc.kind = cons_[lead[0]].lead.kind;
  for (int c : lead) arc.leading.push_back(cons_[c].lead);
  arc.start = start;
  arc_leading_[arc.id] = lead;
  P2 p0;
  p0[axis] = z0[Q];
  p0[1 - axis] = fixed;
  const Vertex v0 =
      make_vertex(p0[0], p0[1], z0.data(), Q, false, detail::residual_of(arc_system(lead, axis, fixed), z0));
  this->follow_both_ways(arc, v0, both_ways, from_end_point, [&](double sign, std::vector<Vertex>& out, int& end) {
    // Where no step could be taken: a singular point of the report.
    auto singular = [&](P2 at, const Z& u, int) {
      rep_.singular_points.push_back({int(rep_.singular_points.size()), branch, at[0], at[1],
                                      std::vector<double>(u.begin(), u.begin() + Q), "arc " + std::to_string(arc.id),
                                      false});
    };
    const detail::ArcFamily<n, K> fam{&model_, arc_limits(lead), opt_.z};
    return this->follow(fam, z0, axis, fixed, {sign * dir[0], sign * dir[1]}, arc.id, branch, lead,
                        detail::StepRule::balanced, out, end, singular);
  });
  say("continuation", "arc " + std::to_string(arc.id) + " (" + leading_name(lead) + "): " +
                          std::to_string(arc.vertices.size()) + " vertices, stops " + to_string(arc.stop_forward) + " / " +
                          to_string(arc.stop_backward));
  rep_.arcs.push_back(std::move(arc));
}

template <int n>
double RedundantTracer<n>::margin_at(double x, double y) const {
  const Eigen::Vector3d C(x, y, opt_.z);
  try {
    if (opt_.ideal) {
      const IdealMargin im = ideal_margin(model_, C);
      if (im.ok) return im.margin;
      const std::vector<double> q = ideal_ik(model_, C);
      double m = 0.0;
      for (int i = 0; i < n; ++i) m = std::max(m, std::hypot(q[3 * i], q[3 * i + 1]));
      return m;
    }
    TensionMarginOptions to;
    to.tension = opt_.exact_tension ? LimitKind::tension_a : LimitKind::tension_b;
    const TensionMargin tm = tension_margin(model_, C, to);
    if (tm.ok) return tm.margin;
    return solve_ik(model_, C).max_tension;
  } catch (const PoseOutsideWorkspace&) {
    return INFINITY;
  } catch (const std::exception&) {
    return NAN;
  }
}

// A pose is inside (margin <= T) as soon as one IK solution there has every tension below T: the
// margin is the least largest tension over the IK variety. Such a q is looked for from the
// vertices nearest to the pose (the nearest of each arc, the closest arcs first), whose q are IK
// solutions: minimum-norm Gauss-Newton (solve_ik_from) in steps of 10 cm along the segment to the
// pose, then descent of the largest tension within the variety (lower_tensions). A witness shows
// margin <= T directly (to the IK residual, floating point as the margin); when none is found
// (the faces outside, faces whose margin is T within a few hundredths of a newton) the Ipopt
// min-max decides, ~80 ms per face.
template <int n>
bool RedundantTracer<n>::inside_witness(double x, double y) const {
  struct Near {
    double d;
    int arc, vertex;
  };
  std::vector<Near> near;
  for (int a = 0; a < int(rep_.arcs.size()); ++a) {
    const auto& vs = rep_.arcs[a].vertices;
    Near best{INFINITY, a, -1};
    for (int k = 0; k < int(vs.size()); ++k) {
      const double d = std::hypot(vs[k].x - x, vs[k].y - y);
      if (int(vs[k].q.size()) >= Q && d < best.d) best = {d, a, k};
    }
    if (best.vertex >= 0) near.push_back(best);
  }
  std::sort(near.begin(), near.end(), [](const Near& u, const Near& v) { return u.d < v.d; });
  constexpr int tries = 3;
  constexpr double step = 0.1;  // [m]
  const Eigen::Vector3d C(x, y, opt_.z);
  for (int i = 0; i < int(near.size()) && i < tries; ++i) {
    const Vertex& v = rep_.arcs[near[i].arc].vertices[near[i].vertex];
    std::vector<double> q(v.q.begin(), v.q.begin() + Q);
    const int m = std::max(1, int(std::ceil(near[i].d / step)));
    bool reached = true;
    for (int s = 1; s <= m && reached; ++s) {
      const double t = double(s) / m;
      try {
        q = solve_ik_from(model_, Eigen::Vector3d(v.x + t * (x - v.x), v.y + t * (y - v.y), opt_.z), q).q;
      } catch (const std::exception&) {
        reached = false;
      }
    }
    if (reached && lower_tensions(C, q) < -1e-9) return true;
  }
  return false;
}

// Lowers the largest tension violation over the IK variety at C from q (an IK solution), until it
// is below 0 or no step helps: the variety's tangent at q is the kernel Z of J_q (n - 6
// dimensional); with g_c = Z^T grad v_c for the cables within 0.02 of the largest violation, the
// direction d (unit, in Z's coordinates) minimising max_c g_c . d is among -g_c / |g_c| and, in two
// dimensions, the directions where two of the g_c . d are equal; a step along Z d, back onto the
// variety by solve_ik_from, is kept when the largest violation decreases (halved up to 12 times).
// Floating point; returns the largest violation at the final q.
template <int n>
double RedundantTracer<n>::lower_tensions(const Eigen::Vector3d& C, std::vector<double>& q) const {
  constexpr int R = 2 * n + 6, D = Q - R;
  std::vector<int> tension;
  for (int c = 0; c < int(cons_.size()); ++c)
    if (cons_[c].lead.kind == ConstraintKind::tension) tension.push_back(c);
  auto largest = [&](const std::vector<double>& qq) -> double {
    if (!cables_pull(qq.data())) return INFINITY;
    double v = -INFINITY;
    for (int c : tension) v = std::max(v, violation(c, qq.data()));
    return v;
  };
  const IkSystem<n> ik(model_, C);
  double vmax = largest(q);
  for (int it = 0; it < 20 && vmax >= -1e-9; ++it) {
    Qv qa;
    std::copy(q.begin(), q.end(), qa.begin());
    Eigen::Matrix<double, R, 1> f;
    Eigen::Matrix<double, R, Q> J;
    evaluate_with_jacobian(ik, qa, f, J);
    const Eigen::HouseholderQR<Eigen::Matrix<double, Q, R>> qr(J.transpose());
    const Eigen::Matrix<double, Q, Q> Qm = qr.householderQ();
    const Eigen::Matrix<double, Q, D> Z = Qm.template rightCols<D>();
    std::vector<Eigen::Matrix<double, D, 1>> g;
    for (int c : tension) {
      if (!(violation(c, q.data()) >= vmax - 0.02)) continue;
      using D3 = Dual<double, 3>;
      const int i = cons_[c].lim.cable;
      std::array<D3, Q> qd;
      for (int k = 0; k < Q; ++k) qd[k] = D3(q[k]);
      for (int k = 0; k < 3; ++k) qd[3 * i + k] = D3::variable(q[3 * i + k], k);
      const D3 vc = model_.limit_residual(cons_[c].lim, qd.data()) * cons_[c].sign;
      Eigen::Matrix<double, Q, 1> grad = Eigen::Matrix<double, Q, 1>::Zero();
      for (int k = 0; k < 3; ++k) grad(3 * i + k) = vc.v[k];
      g.push_back(Z.transpose() * grad);
    }
    std::vector<Eigen::Matrix<double, D, 1>> cand;
    for (const auto& a : g)
      if (a.norm() > 0.0) cand.push_back(-a.normalized());
    if constexpr (D == 2)
      for (std::size_t a = 0; a < g.size(); ++a)
        for (std::size_t b = a + 1; b < g.size(); ++b) {
          const Eigen::Matrix<double, 2, 1> e = g[a] - g[b];
          if (!(e.norm() > 0.0)) continue;
          const Eigen::Matrix<double, 2, 1> p = Eigen::Matrix<double, 2, 1>(-e(1), e(0)).normalized();
          cand.push_back(p);
          cand.push_back(-p);
        }
    double best = INFINITY;
    Eigen::Matrix<double, D, 1> dir = Eigen::Matrix<double, D, 1>::Zero();
    for (const auto& d : cand) {
      double worst = -INFINITY;
      for (const auto& a : g) worst = std::max(worst, a.dot(d));
      if (worst < best) best = worst, dir = d;
    }
    if (!(best < 0.0)) break;
    bool moved = false;
    double alpha = std::max(0.02, 2.0 * std::fabs(vmax)) / -best;
    for (int h = 0; h < 12 && !moved; ++h, alpha *= 0.5) {
      const Eigen::Matrix<double, Q, 1> dq = alpha * (Z * dir);
      std::vector<double> qt(Q);
      for (int k = 0; k < Q; ++k) qt[k] = q[k] + dq(k);
      try {
        qt = solve_ik_from(model_, C, qt).q;
      } catch (const std::exception&) {
        continue;
      }
      const double vt = largest(qt);
      if (vt < vmax) {
        q = qt;
        vmax = vt;
        moved = true;
      }
    }
    if (!moved) break;
  }
  return vmax;
}

// The KKT condition of min s s.t. violation_c(q) <= s on the IK variety at an arc point: the left
// null vector w of K = [J_q IK; grad of the leading constraints] gives sum mu_i grad f_i +
// sum lambda_j grad v_j = 0; the point is a local min-max (the margin equals T locally) when the
// lambda_j are all of one sign. Returns +1 (one sign), -1 (mixed), 0 (degenerate).
template <int n>
int RedundantTracer<n>::local_kkt_sign(const std::vector<int>& lead, const Vertex& v) const {
  const ArcSys sys = arc_system(lead, 0, v.y);
  Z z;
  std::copy(v.q.begin(), v.q.begin() + Q, z.begin());
  z[Q] = v.x;
  Eigen::Matrix<double, ArcSys::M, 1> f;
  Eigen::Matrix<double, ArcSys::M, ArcSys::N> J;
  evaluate_with_jacobian(sys, z, f, J);
  Eigen::Matrix<double, ArcSys::M, Q> Kq = J.template leftCols<Q>();
  for (int j = 0; j < K; ++j) Kq.row(2 * n + 6 + j) *= cons_[lead[j]].sign;
  // w: the last column of Q in the pivoted QR of K (M = Q + 1 rows), orthogonal to K's columns;
  // K is of full rank when the last pivot of R is not negligible (a rank-revealing QR, much
  // cheaper than the SVD at every vertex).
  const Eigen::ColPivHouseholderQR<Eigen::Matrix<double, ArcSys::M, Q>> qr(Kq);
  const auto& R = qr.matrixQR();
  if (!(std::fabs(R(Q - 1, Q - 1)) > 1e-8 * std::fabs(R(0, 0)))) return 0;
  Eigen::Matrix<double, ArcSys::M, 1> w = Eigen::Matrix<double, ArcSys::M, 1>::Zero();
  w(ArcSys::M - 1) = 1.0;
  w = qr.householderQ() * w;
  int pos = 0, neg = 0;
  double big = 0.0;
  for (int j = 0; j < K; ++j) big = std::max(big, std::fabs(w(2 * n + 6 + j)));
  for (int j = 0; j < K; ++j) {
    const double l = w(2 * n + 6 + j);
    if (std::fabs(l) <= 1e-9 * big) return 0;
    (l > 0 ? pos : neg)++;
  }
  return pos == K || neg == K ? 1 : -1;
}

// Arcs are split where their local KKT signs change. The outer border is where the margin
// crosses T, which needs the multipliers of the arc's three cables all of one sign; an arc of a
// triplet leaves the outer border where one of them changes sign (another triplet or a piece with
// fewer cables at T takes over there), so a claim "outer" and its certificate (verify/: the
// multipliers proven positive over every vertex box and tube) are about one-sign pieces. Runs of
// at least two one-sign vertices become arcs; what lies between them (mixed or degenerate signs)
// becomes the arcs in between, sharing the boundary vertices.
template <int n>
void RedundantTracer<n>::split_by_kkt() {
  std::vector<Arc> out;
  std::vector<std::vector<int>> kkt;
  std::map<int, std::vector<int>> leading;
  long splits = 0;
  for (Arc& a : rep_.arcs) {
    const std::vector<int> lead = arc_leading_.at(a.id);
    const int V = int(a.vertices.size());
    std::vector<int> s(V);
    for (int k = 0; k < V; ++k) s[k] = local_kkt_sign(lead, a.vertices[k]);
    std::vector<int> cuts{0};
    for (int k = 0; k < V;) {
      if (s[k] != 1) {
        ++k;
        continue;
      }
      int e = k;
      while (e + 1 < V && s[e + 1] == 1) ++e;
      if (e > k) {
        if (k > cuts.back()) cuts.push_back(k);
        if (e > cuts.back()) cuts.push_back(e);
      }
      k = e + 1;
    }
    if (V > 1 && cuts.back() != V - 1) cuts.push_back(V - 1);
    const int pieces = std::max(1, int(cuts.size()) - 1);
    splits += pieces - 1;
    for (int p = 0; p < pieces; ++p) {
      Arc b = a;
      b.id = int(out.size());
      if (pieces > 1) {
        b.vertices.assign(a.vertices.begin() + cuts[p], a.vertices.begin() + cuts[p + 1] + 1);
        b.closed = false;
        if (p > 0) {
          // The previous piece, whose last vertex is this one's first (ids as renumbered here).
          b.start = "split of arc " + std::to_string(b.id - 1) + " (" + a.start + ")";
          b.stop_backward = {StopKind::split};
        }
        if (p + 1 < pieces) b.stop_forward = {StopKind::split};
        b.end_points.clear();
        for (int e : a.end_points) {
          const EndPoint& ep = rep_.end_points[e];
          const Vertex& f = b.vertices.front();
          const Vertex& l = b.vertices.back();
          if ((p == 0 && ep.x == f.x && ep.y == f.y) || (p + 1 == pieces && ep.x == l.x && ep.y == l.y))
            b.end_points.push_back(e);
        }
      }
      kkt.emplace_back(s.begin() + (pieces > 1 ? cuts[p] : 0), s.begin() + (pieces > 1 ? cuts[p + 1] + 1 : V));
      leading[b.id] = lead;
      out.push_back(std::move(b));
    }
  }
  for (EndPoint& e : rep_.end_points) e.arcs.clear();
  for (const Arc& a : out)
    for (int e : a.end_points) rep_.end_points[e].arcs.push_back(a.id);
  rep_.arcs = std::move(out);
  arc_leading_ = std::move(leading);
  kkt_ = std::move(kkt);
  rep_.counts["kkt_splits"] = splits;
}

template <int n>
void RedundantTracer<n>::classify() {
  detail::ClassifyInput in;
  in.T = opt_.T;
  long evaluations = 0;
  in.margin = [&](double x, double y) {
    ++evaluations;
    return margin_at(x, y);
  };
  if (!opt_.ideal) in.inside_witness = [&](double x, double y) { return inside_witness(x, y); };
  const detail::ClassifyOutput out = detail::classify_arcs(in, rep_);
  long outer = 0, interior = 0, kkt_agree = 0, kkt_checked = 0;
  std::ostringstream roles;
  for (std::size_t a = 0; a < rep_.arcs.size(); ++a) {
    Arc& arc = rep_.arcs[a];
    arc.border = out.arcs[a].role();
    // The local KKT sign along the arc (split_by_kkt: one sign at every vertex, or not): an arc
    // that the faces put on the outer border is claimed outer only with one sign at every vertex
    // (verify/ then proves it over the vertex boxes and the tubes); else it is "mixed".
    long one = 0, mixed = 0, degenerate = 0;
    for (int s : kkt_[a]) {
      one += s > 0;
      mixed += s < 0;
      degenerate += s == 0;
    }
    if (arc.border == BorderRole::outer && (mixed > 0 || degenerate > 0)) arc.border = BorderRole::mixed;
    outer += arc.border == BorderRole::outer;
    interior += arc.border == BorderRole::interior;
    if (arc.border == BorderRole::outer || arc.border == BorderRole::interior) {
      ++kkt_checked;
      const bool agree = arc.border == BorderRole::outer ? mixed == 0 : mixed >= one;  // outer: every vertex
      kkt_agree += agree;
    }
    roles << (a ? ", " : "") << arc.id << ":" << to_string(arc.border) << "(kkt " << one << "+/" << mixed << "-)";
  }
  rep_.counts["faces"] = out.faces;
  rep_.counts["faces_inside"] = out.faces_inside;
  rep_.counts["faces_undecided"] = out.faces_undecided;
  rep_.counts["faces_without_point"] = out.faces_without_point;
  rep_.counts["outer_arcs"] = outer;
  rep_.counts["mixed_arcs"] = long(rep_.arcs.size()) - outer - interior;
  rep_.counts["interior_arcs"] = interior;
  rep_.counts["margin_evaluations"] = evaluations;
  rep_.counts["faces_inside_by_witness"] = out.faces_by_witness;
  rep_.counts["kkt_agreeing_arcs"] = kkt_agree;
  rep_.counts["kkt_checked_arcs"] = kkt_checked;
  rep_.notes.push_back("regions: faces of the arrangement of all arcs whose interior point has a tension margin <= T "
                       "(an IK solution there with every tension below T, else the Ipopt min-max; not certified); arc "
                       "roles from the faces on either side");
  rep_.notes.push_back("arc roles (kkt: vertices with multipliers of one sign / of mixed signs): " + roles.str());
}

template <int n>
Report RedundantTracer<n>::run() {
  const auto t_all = Clock::now();
  auto t0 = Clock::now();
  const Qv q0 = start_solution();
  rep_.counts["ik_solutions"] = 1;
  rep_.counts["branches"] = 1;
  std::vector<Extremal> extremal;
  for (int axis = 0; axis < 2; ++axis)
    for (double sign : {1.0, -1.0}) extremal_search(q0, axis, sign, extremal);
  rep_.counts["extremal_poses"] = long(extremal.size());
  rep_.timings["extremal"] = seconds_since(t0);
  rep_.counts["kantorovich_tests_extremal"] = tests_;
  long tests_before = tests_;

  t0 = Clock::now();
  this->continue_from(extremal);
  rep_.counts["first_arcs"] = long(rep_.arcs.size());
  rep_.timings["continuation"] = seconds_since(t0);
  rep_.counts["kantorovich_tests_continuation"] = tests_ - tests_before;
  tests_before = tests_;

  t0 = Clock::now();
  completion();
  rep_.timings["completion"] = seconds_since(t0);
  rep_.counts["kantorovich_tests_completion"] = tests_ - tests_before;
  rep_.timings["singular"] = 0.0;

  t0 = Clock::now();
  split_by_kkt();
  rep_.timings["kkt_split"] = seconds_since(t0);
  // The border beyond the split points: pieces with fewer cables at T (redundant_kkt.hpp).
  t0 = Clock::now();
  if (opt_.ideal) {
    rep_.notes.push_back("ideal cables: no stationary pieces (the border of the ideal-cable LP is made of vertices with "
                         "n - 5 cables at a bound)");
  } else {
    detail::StationaryInput in;
    in.model = &model_;
    in.cons = &cons_;
    in.opt = &opt_;
    in.say = opt_.progress;
    detail::trace_stationary_pieces<n>(in, rep_, arc_leading_, kkt_);
  }
  rep_.timings["stationary"] = seconds_since(t0);
  // Every arc exists and has its final id: where two of them cross on different IK solutions
  // (the interior "criss-crossed by arcs"), certified (redundant_crossings.hpp).
  rep_.timings["crossings"] = 0.0;
  if (opt_.crossings) {
    detail::RedundantCrossingOptions co;
    co.z = opt_.z;
    co.certify = opt_.certified;
    co.progress = opt_.progress;
    detail::list_redundant_crossings(model_, cons_, co, rep_);
  }
  t0 = Clock::now();
  if (opt_.regions) classify();
  rep_.timings["regions"] = seconds_since(t0);
  rep_.timings["total"] = seconds_since(t_all);

  rep_.counts["border_arcs"] = long(rep_.arcs.size());
  rep_.counts["singular_curves"] = 0;
  if (!opt_.crossings) rep_.counts["crossings"] = 0;
  rep_.notes.push_back("n > 6: singular curves are not traced; singular points met are listed");
  this->count_and_close();
  return rep_;
}

// Eigen spreads its larger products (the 48 x 48 Krawczyk tests of the stationary pieces, the
// 50 x 50 crossing tests) over every OpenMP thread by itself: the trace uses opt.threads, no more
// (a 1-thread COGIRO trace spent ~5 % of its samples in OpenMP spin-waits). Restored on return.
struct EigenThreads {
  int saved;
  explicit EigenThreads(int threads) : saved(Eigen::nbThreads()) { Eigen::setNbThreads(std::max(1, threads)); }
  ~EigenThreads() { Eigen::setNbThreads(saved); }
  EigenThreads(const EigenThreads&) = delete;
  EigenThreads& operator=(const EigenThreads&) = delete;
};

}  // namespace

Report trace_redundant(const Robot& robot, const TraceOptions& opt) {
  const EigenThreads eigen_threads(opt.threads);
  // 8 cables only: no 7-cable robot exists to test the tracer on, and verify handles 6 and 8.
  if (robot.n() != 8)
    throw std::invalid_argument(robot.name + ": the tracer for more than 6 cables handles 8 cables, not " +
                                std::to_string(robot.n()));
  return RedundantTracer<8>(robot, opt).run();
}

}  // namespace catena::workspace
