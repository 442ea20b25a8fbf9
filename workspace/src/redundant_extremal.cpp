// Section IV-B: from the start pose along x and y, moves with n - 6 - a unstrained lengths fixed
// (a constraints at their bound), until n - 5 constraints are at their bound: a border point.
#include <algorithm>
#include <cmath>

#include "catena/robots/ik.hpp"
#include "catena/robots/ideal.hpp"
#include "catena/solvers/kantorovich.hpp"
#include "catena/solvers/newton.hpp"
#include "catena/workspace/step.hpp"
#include "redundant_systems.hpp"
#include "redundant_tracer.hpp"

namespace catena::workspace::redundant {

namespace {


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

}  // namespace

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

template RedundantTracer<kCables>::Qv RedundantTracer<kCables>::start_solution();
template void RedundantTracer<kCables>::extremal_search(const Qv&, int, double, std::vector<Extremal>&);

}  // namespace catena::workspace::redundant
