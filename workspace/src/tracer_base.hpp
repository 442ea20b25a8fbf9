// Private: the part of the border tracer that does not depend on the number of cables n: the
// model and the constraints of the slice, the report being built, the tests on an IK solution q
// of a pose (3n unknowns: Fx, Fz, L0 per cable), and the stages written once for every n: the arcs
// through the extremal poses (III-B), end-points, completion (III-C), the report's counts.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "catena/report/report.hpp"
#include "catena/robots/model.hpp"
#include "catena/robots/robot.hpp"
#include "catena/robots/systems.hpp"
#include "catena/solvers/kantorovich.hpp"
#include "catena/solvers/newton.hpp"
#include "catena/workspace/step.hpp"
#include "catena/workspace/tracer.hpp"
#include "follow.hpp"
#include "trace_setup.hpp"

namespace catena::workspace::detail {

// Derived: the tracer (CRTP), whose trace_arc_from the stages call.
template <int n, class Derived>
class TracerBase {
 public:
  static constexpr int Q = 3 * n;

 protected:
  // A pose where a motion from the start pose met the border (III-A): the first arc's start.
  struct Extremal {
    int branch;                   // the IK branch it was found on
    std::vector<int> leading;     // the constraints at their bound (indices, sorted)
    std::array<double, Q + 1> z;  // (q, free coordinate)
    int axis;                     // the free axis
    double fixed;                 // the other coordinate
    std::string dir;              // the motion: x+, x-, y+, y-
    bool certified;
  };

  TracerBase(const Robot& robot, const TraceOptions& opt)
      : opt_(opt), model_(traced_robot(robot, opt), opt.rpy), cons_(border_constraints(opt, model_)),
        sopt_(step_options(opt)) {
    fill_header(rep_, robot, model_, opt);
  }

  void say(const std::string& stage, const std::string& msg) {
    throw_if_cancelled(sopt_);
    if (opt_.progress) opt_.progress(stage, msg);
  }
  // Constraint c's violation at q: > 0 beyond its bound.
  double violation(int c, const double* q) const { return cons_[c].sign * model_.limit_residual(cons_[c].lim, q); }
  // Every cable pulls (Fx > 0) with a positive unstrained length.
  bool cables_pull(const double* q) const {
    for (int i = 0; i < n; ++i)
      if (!(q[3 * i] > 0.0 && q[3 * i + 2] > 0.0)) return false;
    return true;
  }
  // The first constraint (not in `skip`) that q_new violates, with the fraction of the step
  // [q_old, q_new] where its violation crosses 0.
  template <class Skip>
  std::optional<std::pair<int, double>> first_violated(const double* q_old, const double* q_new,
                                                       const Skip& skip) const {
    std::optional<std::pair<int, double>> best;
    for (int c = 0; c < int(cons_.size()); ++c) {
      if (std::find(skip.begin(), skip.end(), c) != skip.end()) continue;
      const double vn = violation(c, q_new);
      if (!(vn > 0.0)) continue;
      const double vo = std::min(violation(c, q_old), 0.0);
      const double t = vo == vn ? 1.0 : vo / (vo - vn);
      if (!best || t < best->second) best = {c, t};
    }
    return best;
  }
  // A curve of family Fam (ArcFamily, or the 6-cable singular curves) from z, for arc arc_id on
  // `branch` with the leading constraints `lead` (follow_curve, follow.hpp). lost(at, z, axis)
  // hears where no step could be taken.
  template <class Fam, class Lost>
  Stop follow(const Fam& fam, const std::array<double, Fam::N>& z, int axis, double p, P2 dir, int arc_id, int branch,
              const std::vector<int>& lead, StepRule rule, std::vector<Vertex>& out, int& end_point, Lost&& lost) {
    struct Host {
      TracerBase& t;
      int branch, arc_id;
      const std::vector<int>& lead;
      Lost& lost_at;
      auto first_violated(const double* z_old, const double* z_new) const {
        return t.first_violated(z_old, z_new, lead);
      }
      // The end-point's constraints in the report's order: 6 cables, the arc's, then the one met;
      // more, sorted.
      int end_point(int c, const double* u, P2 at) const {
        std::vector<int> all = lead;
        all.push_back(c);
        if (n > 6) std::sort(all.begin(), all.end());
        return t.solve_end_point(branch, all, u, at[0], at[1], arc_id);
      }
      Vertex end_vertex(int e) const {
        const EndPoint& ep = t.rep_.end_points[e];
        return make_vertex(ep.x, ep.y, ep.q.data(), Q, false, 0.0);
      }
      void lost(P2 at, const std::array<double, Fam::N>& u, int ax) const { lost_at(at, u, ax); }
      bool admissible(const double* u) const { return t.cables_pull(u); }
      bool same_solution(const double* a, const double* b) const { return q_distance(a, b, Q) < 0.05; }
    } host{*this, branch, arc_id, lead, lost};
    return follow_curve(fam, z, axis, p, dir, opt_, rule, sopt_, host, out, end_point, tests_);
  }

  // A curve of the border from its vertex v0: followed one way (go(+1, out, end_point), along its
  // direction) and, unless it closed, the other way (go(-1, ...)) when both_ways; else it starts
  // at end-point from_end_point (-1: at the start pose). Fills the arc's vertices, stops and
  // end-points, and lists it with from_end_point.
  template <class Go>
  void follow_both_ways(Arc& arc, const Vertex& v0, bool both_ways, int from_end_point, Go&& go) {
    std::vector<Vertex> fwd, bwd;
    int e_f = -1, e_b = -1;
    arc.stop_forward = go(1.0, fwd, e_f);
    if (arc.stop_forward.kind == StopKind::closed) {
      arc.closed = true;
      arc.stop_backward = {StopKind::closed};
    } else if (both_ways) {
      arc.stop_backward = go(-1.0, bwd, e_b);
    } else {
      arc.stop_backward = {from_end_point >= 0 ? StopKind::end_point : StopKind::start};
      e_b = from_end_point;
    }
    std::reverse(bwd.begin(), bwd.end());
    arc.vertices = bwd;
    arc.vertices.push_back(v0);
    arc.vertices.insert(arc.vertices.end(), fwd.begin(), fwd.end());
    if (arc.closed) arc.vertices.push_back(v0);
    if (e_b >= 0) arc.end_points.push_back(e_b);
    if (e_f >= 0) arc.end_points.push_back(e_f);
    if (from_end_point >= 0) {
      auto& arcs = rep_.end_points[from_end_point].arcs;
      if (std::find(arcs.begin(), arcs.end(), arc.id) == arcs.end()) arcs.push_back(arc.id);
    }
  }
  // The end-point (III-B) where an arc meets another constraint near (x, y, q_guess): the border
  // system with every constraint of `all` at its bound, x and y free (damped Newton, then the
  // Kantorovich test when certified), kept if it lands within four steps with the cables pulling
  // and every other constraint satisfied. `all` lists its constraints in the report's order. An
  // end-point with the same constraints, pose and solution is returned again. -1: none.
  int solve_end_point(int branch, const std::vector<int>& all, const double* q_guess, double x, double y, int arc) {
    constexpr int K = n - 5;  // leading constraints of an arc
    std::array<Limit, K + 1> lim;
    for (int j = 0; j <= K; ++j) lim[j] = cons_[all[j]].lim;
    const BorderSystem<n, K + 1> sys(model_, lim, Eigen::Vector3d(0, 0, opt_.z));
    std::array<double, Q + 2> z;
    std::copy(q_guess, q_guess + Q, z.begin());
    z[Q] = x;
    z[Q + 1] = y;
    NewtonOptions no;
    no.damped = true;
    const NewtonResult nr = newton(sys, z, no);
    if (!nr.converged || !cables_pull(z.data())) return -1;
    if (std::hypot(z[Q] - x, z[Q + 1] - y) > 4.0 * opt_.step) return -1;
    for (int o = 0; o < int(cons_.size()); ++o)
      if (std::find(all.begin(), all.end(), o) == all.end() && violation(o, z.data()) > 1e-9) return -1;
    const std::vector<double> q(z.begin(), z.begin() + Q);
    std::vector<int> key = all;
    std::sort(key.begin(), key.end());
    int id = -1;
    for (const EndPoint& e : rep_.end_points) {
      const auto known = end_constraints_.find(e.id);
      if (known != end_constraints_.end() && known->second == key && std::hypot(e.x - z[Q], e.y - z[Q + 1]) < 1e-6 &&
          q_distance(e.q, q, Q) < 1e-5) {
        id = e.id;
        break;
      }
    }
    if (id < 0) {
      EndPoint e;
      e.id = int(rep_.end_points.size());
      e.branch = branch;
      e.x = z[Q];
      e.y = z[Q + 1];
      e.q = q;
      for (int c : all) e.leading.push_back(cons_[c].lead);
      if (opt_.certified) {
        KantorovichOptions ko;
        ko.scale = unknown_scale(z, q_floor(n, 2));
        e.certified = kantorovich(sys, z, ko).certified();
        ++tests_;
      }
      end_constraints_[e.id] = key;
      rep_.end_points.push_back(e);
      id = e.id;
    }
    auto& arcs = rep_.end_points[id].arcs;
    if (std::find(arcs.begin(), arcs.end(), arc) == arcs.end()) arcs.push_back(arc);
    return id;
  }
  // III-C, completion: every end-point not yet used starts the arcs of its other constraint sets
  // (all but one of its constraints), each on the side where the one left out is satisfied.
  void completion() {
    constexpr int K = n - 5;
    for (std::size_t i = 0; i < rep_.end_points.size() && int(rep_.arcs.size()) < opt_.max_arcs; ++i) {
      if (rep_.end_points[i].used_as_start) continue;
      rep_.end_points[i].used_as_start = true;
      const EndPoint e = rep_.end_points[i];
      const std::vector<int> all = end_constraints_[e.id];
      for (int drop = 0; drop <= K; ++drop) {
        std::vector<int> lead;
        for (int j = 0; j <= K; ++j)
          if (j != drop) lead.push_back(all[j]);
        const int co = all[drop];
        bool have = false;
        for (int a : rep_.end_points[i].arcs)
          if (arc_leading_.at(a) == lead) have = true;
        if (have) continue;
        // The free coordinate: x for 6 cables (the paper's); for more, the one whose system is
        // better conditioned (smaller |dz/dp|).
        int axis = 0;
        Eigen::Matrix<double, Q + 1, 1> dz;
        std::array<double, Q + 1> z;
        std::copy(e.q.begin(), e.q.end(), z.begin());
        for (int ax : {0, 1}) {
          if (ax == 1 && n == 6) break;
          std::array<double, Q + 1> zz = z;
          zz[Q] = ax == 0 ? e.x : e.y;
          const ArcFamily<n, K> fam{&model_, arc_limits(lead), opt_.z};
          auto make = [&](double pp) { return fam.make(ax, pp, zz); };
          const auto d = parameter_derivative(make, ax == 0 ? e.y : e.x, zz);
          if (d.allFinite() && (ax == 0 || !dz.allFinite() || std::fabs(d(Q)) < std::fabs(dz(Q)))) {
            if (ax == 1 && dz.allFinite() && std::fabs(dz(Q)) <= 1.0) break;
            axis = ax;
            dz = d;
          }
          if (ax == 0) dz = d;
        }
        if (!dz.allFinite()) {
          rep_.notes.push_back("end-point " + std::to_string(e.id) + ": the arc (" + leading_name(lead) +
                               ") is singular there");
          continue;
        }
        z[Q] = axis == 0 ? e.x : e.y;
        const double fixed = axis == 0 ? e.y : e.x;
        std::array<double, Q + 1> zp = z, zm = z;
        const double h = 1e-4;
        for (int k = 0; k <= Q; ++k) {
          zp[k] += h * dz(k);
          zm[k] -= h * dz(k);
        }
        const double slope = violation(co, zp.data()) - violation(co, zm.data());
        const double s = slope < 0 ? 1.0 : -1.0;  // along increasing fixed coordinate when s > 0
        P2 dir;
        dir[axis] = s * dz(Q);
        dir[1 - axis] = s;
        const double dn = std::hypot(dir[0], dir[1]);
        dir = {dir[0] / dn, dir[1] / dn};
        say("completion", "end-point " + std::to_string(e.id) + " starts the arc (" + leading_name(lead) + ")");
        self().trace_arc_from(e.branch, lead, z, axis, fixed, "end-point " + std::to_string(e.id), false, dir, e.id);
        if (int(rep_.arcs.size()) >= opt_.max_arcs) {
          rep_.notes.push_back("completion stopped at max_arcs = " + std::to_string(opt_.max_arcs));
          break;
        }
      }
    }
  }
  // The limits of the constraints `lead`, in that order.
  std::array<Limit, n - 5> arc_limits(const std::vector<int>& lead) const {
    std::array<Limit, n - 5> l;
    for (int j = 0; j < n - 5; ++j) l[j] = cons_[lead[j]].lim;
    return l;
  }
  // The constraints `lead` as the progress messages name them: t3,l5 (tension of cable 3, ...).
  std::string leading_name(const std::vector<int>& lead) const {
    std::string s;
    for (std::size_t j = 0; j < lead.size(); ++j) {
      if (j) s += ',';
      s += to_string(cons_[lead[j]].lead.kind)[0];
      s += std::to_string(cons_[lead[j]].lead.cable);
    }
    return s;
  }
  // Whether (x, y) with solution q lies on an arc of `lead` already traced on the branch: within
  // half a step of a chord, q within 0.1 of the chord's interpolation at the nearest point, in
  // units of the floors (10 N, 1 m). A relative distance would blow up where a force passes near 0
  // (cable 6 near the S4/S5 end-point, which made --float trace S5 twice); the sheets of the IK
  // differ by metres of L0.
  bool on_traced_arc(int branch, const std::vector<int>& lead, double x, double y,
                     const std::array<double, Q>& q) const {
    const std::vector<double> fl = q_floor(n, 0);
    for (const Arc& a : rep_.arcs) {
      if (a.branch != branch || arc_leading_.at(a.id) != lead) continue;
      for (std::size_t k = 0; k + 1 < a.vertices.size(); ++k) {
        const Vertex& u = a.vertices[k];
        const Vertex& w = a.vertices[k + 1];
        const P2 pu{u.x, u.y}, pw{w.x, w.y};
        if (!(distance_to_segment({x, y}, pu, pw) < 0.5 * opt_.step + 1e-6)) continue;
        const double dx = pw[0] - pu[0], dy = pw[1] - pu[1], l2 = dx * dx + dy * dy;
        const double t = l2 > 0.0 ? std::clamp(((x - pu[0]) * dx + (y - pu[1]) * dy) / l2, 0.0, 1.0) : 0.0;
        double d = 0.0;
        for (int i = 0; i < Q; ++i) {
          const double qi = u.q[i] + t * (w.q[i] - u.q[i]);
          d = std::max(d, std::fabs(qi - q[i]) / std::max({std::fabs(qi), std::fabs(q[i]), fl[i]}));
        }
        if (d < 0.1) return true;
      }
    }
    return false;
  }
  // III-B: the arc through each extremal pose, unless one already traced passes through it.
  void continue_from(const std::vector<Extremal>& extremal) {
    for (const Extremal& e : extremal) {
      std::array<double, Q> q;
      std::copy(e.z.begin(), e.z.begin() + Q, q.begin());
      P2 at;
      at[e.axis] = e.z[Q];
      at[1 - e.axis] = e.fixed;
      if (on_traced_arc(e.branch, e.leading, at[0], at[1], q)) {
        say("continuation", "extremal pose " + e.dir + " lies on an arc already traced");
        continue;
      }
      P2 dir{0.0, 0.0};
      dir[1 - e.axis] = 1.0;  // either way: the first step follows the tangent
      self().trace_arc_from(e.branch, e.leading, e.z, e.axis, e.fixed,
                            "extremal " + e.dir + (e.certified ? "" : " (uncertified)"), true, dir, -1);
    }
  }
  // The counts of the report that every tracer fills the same way, and the note of a --float run.
  void count_and_close() {
    long vertices = 0, certified = 0;
    for (const Arc& a : rep_.arcs)
      for (const Vertex& v : a.vertices) {
        ++vertices;
        certified += v.certified;
      }
    rep_.counts["arcs"] = long(rep_.arcs.size());
    rep_.counts["vertices"] = vertices;
    rep_.counts["certified_vertices"] = certified;
    rep_.counts["end_points"] = long(rep_.end_points.size());
    rep_.counts["singular_points"] = long(rep_.singular_points.size());
    rep_.counts["regions"] = long(rep_.regions.size());
    rep_.counts["kantorovich_tests"] = tests_;
    if (!opt_.certified) rep_.notes.push_back("--float: fixed step, no Kantorovich test; no vertex is certified");
  }

  Derived& self() { return static_cast<Derived&>(*this); }

  TraceOptions opt_;
  CdprModel model_;
  std::vector<Constraint> cons_;
  StepOptions sopt_;
  Report rep_;
  long tests_ = 0;  // Kantorovich tests run
  std::map<int, std::vector<int>> end_constraints_;  // end-point id -> its constraints (indices, sorted)
  std::map<int, std::vector<int>> arc_leading_;      // arc id -> its leading constraints (sorted; none: singular)
};

}  // namespace catena::workspace::detail
