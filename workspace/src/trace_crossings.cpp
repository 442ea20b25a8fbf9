// III-D, crossings: arcs of different sheets that cross (the point M), solved on the crossing
// system, and H_j along x+, x-, y+, y- from each of their IK solutions (the probes of Fig. 3).
#include "tracer_internal.hpp"

namespace catena::workspace::tracer6 {

void Tracer::probe(Crossing& cr, int side, const Qv& q0, std::vector<Seed>& seeds) {
  const double T2 = opt_.T * opt_.T;
  for (int axis = 0; axis < 2; ++axis)
    for (double sign : {1.0, -1.0}) {
      Probe pr;
      pr.arc = cr.arcs[side];
      pr.direction = axis == 0 ? (sign > 0 ? Direction::x_plus : Direction::x_minus) : (sign > 0 ? Direction::y_plus : Direction::y_minus);
      const double fixed = axis == 0 ? cr.y : cr.x;
      auto make = [&](double p) {
        Eigen::Vector3d C(0.0, 0.0, opt_.z);
        C[axis] = p;
        C[1 - axis] = fixed;
        return BorderSystem<n, 0>(model_, {}, C);
      };
      auto record = [&](double s, const Qv& q) {
        std::vector<double> H;
        for (int j = 0; j < n; ++j) {
          const double v = opt_.exact_tension ? tension_a_sq(q[3 * j], q[3 * j + 1], q[3 * j + 2], model_.cable[j].w)
                                              : tension_b_sq(q[3 * j], q[3 * j + 1]);
          H.push_back(v / T2);
        }
        pr.s.push_back(s);
        pr.H.push_back(H);
      };
      const double p0 = axis == 0 ? cr.x : cr.y;
      double p = p0;
      Qv q = q0;
      record(0.0, q);
      pr.stop = ProbeStop::range;
      // The probes are the data of a figure, not a proof: fixed 1 cm floating-point steps (halved
      // near a fold). Certified steps shrank towards step_min near the fold next to M and the
      // probes took 100 s on the T = 520 N slice.
      const double eps = 0.01;
      StepOptions so = sopt_;
      so.certify = false;
      so.eps_min = 1e-5;
      for (int it = 0; std::fabs(p - p0) < 3.0; ++it) {
        if (it == 1000) {
          pr.stop = ProbeStop::steps;
          break;
        }
        const auto dq = parameter_derivative(make, p, q);
        const StepResult<Q> st = continuation_step(make, p, q, dq, sign * eps, q_floor(0), so);
        tests_ += st.tests;
        if (!st.ok) {
          pr.stop = ProbeStop::singular;
          // The probes run past the border (H_j up to 2 T^2, any L0): a fold met outside the
          // workspace is figure data, not a singular point of the workspace, and seeds nothing.
          if (const std::string why = outside(q.data()); !why.empty()) {
            rep_.notes.push_back("crossing " + std::to_string(cr.id) + " probe " + to_string(pr.direction) + " on arc " +
                                 std::to_string(cr.arcs[side]) + " met a fold outside the workspace (" + why +
                                 "): not a singular point of the slice, no singular curve traced from it");
            break;
          }
          seeds.push_back({cr.branches[side], axis == 0 ? p : fixed, axis == 0 ? fixed : p, q, axis,
                           "crossing " + std::to_string(cr.id) + " probe " + to_string(pr.direction) + " on arc " +
                               std::to_string(cr.arcs[side]), sign});
          break;
        }
        q = st.z;
        p += st.eps;
        record(std::fabs(p - p0), q);
        if (*std::max_element(pr.H.back().begin(), pr.H.back().end()) > 2.0) {
          pr.stop = ProbeStop::outside;
          break;
        }
      }
      cr.probes.push_back(std::move(pr));
    }
}

void Tracer::crossings(std::vector<Seed>& seeds) {
  for (std::size_t a = 0; a < rep_.arcs.size(); ++a)
    for (std::size_t b = a + 1; b < rep_.arcs.size(); ++b) {
      const Arc& A = rep_.arcs[a];
      const Arc& B = rep_.arcs[b];
      if (A.kind == ConstraintKind::singular || B.kind == ConstraintKind::singular) continue;
      Polyline pa, pb;
      for (const Vertex& v : A.vertices) pa.push_back({v.x, v.y});
      for (const Vertex& v : B.vertices) pb.push_back({v.x, v.y});
      for (const PolylineHit& h : polyline_crossings(pa, pb)) {
        // Arcs that meet at a shared end-point are not crossings.
        bool at_end = false;
        for (const EndPoint& e : rep_.end_points)
          if (std::hypot(e.x - h.p[0], e.y - h.p[1]) < 1e-6) at_end = true;
        if (at_end) continue;
        Crossing cr;
        cr.id = int(rep_.crossings.size());
        cr.x = h.p[0];
        cr.y = h.p[1];
        cr.arcs = {A.id, B.id};
        cr.branches = {A.branch, B.branch};
        std::vector<double> qa(Q), qb(Q);
        for (int k = 0; k < Q; ++k) {
          qa[k] = A.vertices[h.i].q[k] + h.t * (A.vertices[h.i + 1].q[k] - A.vertices[h.i].q[k]);
          qb[k] = B.vertices[h.j].q[k] + h.u * (B.vertices[h.j + 1].q[k] - B.vertices[h.j].q[k]);
        }
        const int ca = arc_constraint(A.id), cb = arc_constraint(B.id);
        if (q_distance(qa, qb) < 1e-3) {
          rep_.notes.push_back("arcs " + std::to_string(A.id) + " and " + std::to_string(B.id) +
                               " cross with the same IK solution: an end-point the continuation missed");
          cr.q = {qa, qb};
          rep_.crossings.push_back(cr);
          continue;
        }
        const CrossingSystem<n> sys{&model_, {cons_[ca].lim}, {cons_[cb].lim}, opt_.z};
        std::array<double, CrossingSystem<n>::N> u;
        std::copy(qa.begin(), qa.end(), u.begin());
        std::copy(qb.begin(), qb.end(), u.begin() + Q);
        u[2 * Q] = cr.x;
        u[2 * Q + 1] = cr.y;
        NewtonOptions no;
        no.damped = true;
        const NewtonResult nr = newton(sys, u, no);
        if (nr.converged && std::hypot(u[2 * Q] - cr.x, u[2 * Q + 1] - cr.y) < 2.0 * opt_.step) {
          cr.solved = true;
          cr.x = u[2 * Q];
          cr.y = u[2 * Q + 1];
          qa.assign(u.begin(), u.begin() + Q);
          qb.assign(u.begin() + Q, u.begin() + 2 * Q);
          if (opt_.certified) {
            std::vector<double> fl = q_floor(0), fl2 = q_floor(2);
            fl.insert(fl.end(), fl2.begin(), fl2.end());
            KantorovichOptions ko;
            ko.scale = unknown_scale(u, fl);
            cr.certified = kantorovich(sys, u, ko).certified();
            ++tests_;
          }
        }
        cr.q = {qa, qb};
        say("crossings", "arcs " + std::to_string(A.id) + " x " + std::to_string(B.id) + " at (" + std::to_string(cr.x) +
                             ", " + std::to_string(cr.y) + ")" + (cr.certified ? " certified" : ""));
        for (int side = 0; side < 2; ++side) {
          Qv q;
          std::copy(cr.q[side].begin(), cr.q[side].end(), q.begin());
          probe(cr, side, q, seeds);
        }
        rep_.crossings.push_back(std::move(cr));
      }
    }
}

}  // namespace catena::workspace::tracer6
