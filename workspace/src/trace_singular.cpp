// Singular curves: from each seed where a motion met the IK fold, the augmented system
// IK + J_q v = 0 + c . v = 1 and its continuation (Fig. 4).
#include "tracer_internal.hpp"

namespace catena::workspace::tracer6 {

// Where a certified step failed near a fold, the last point can be millimetres from it and q
// moves like the square root of the distance: the augmented system's Newton did not converge
// from there (T = 520 N slice). Plain Newton steps along the same motion, halved on failure,
// bring the seed to within 1e-9 m of the fold first (a starting point, nothing is claimed).
void Tracer::refine_towards_fold(Seed& s) const {
  const double fixed = s.axis == 0 ? s.y : s.x;
  double p = s.axis == 0 ? s.x : s.y;
  Qv q = s.q;
  const std::vector<double> qv0(q.begin(), q.end());
  for (double h = 1e-3; h > 1e-9; h *= 0.5)
    for (int k = 0; k < 40; ++k) {
      Eigen::Vector3d C(0.0, 0.0, opt_.z);
      C[s.axis] = p + s.sign * h;
      C[1 - s.axis] = fixed;
      Qv qn = q;
      if (!newton(BorderSystem<n, 0>(model_, {}, C), qn).converged || !cables_pull(qn.data())) break;
      if (q_distance(std::vector<double>(qn.begin(), qn.end()), std::vector<double>(q.begin(), q.end())) > 0.05) break;
      q = qn;
      p += s.sign * h;
    }
  if (q_distance(std::vector<double>(q.begin(), q.end()), qv0) > 0.5) return;  // went elsewhere: keep the seed
  s.q = q;
  (s.axis == 0 ? s.x : s.y) = p;
}

void Tracer::singular_curves(std::vector<Seed>& seeds) {
  const SingularFamily fam{&model_, opt_.z};
  for (const Seed& s : seeds) {
    if (int(rep_.arcs.size()) >= opt_.max_arcs) break;
    // Kernel of J_q at the last regular point: the starting v.
    const double fixed = s.axis == 0 ? s.y : s.x;
    Seed r = s;
    if (s.sign != 0.0) refine_towards_fold(r);
    Eigen::Vector3d C(r.x, r.y, opt_.z);
    Eigen::Matrix<double, Q, 1> f;
    Eigen::Matrix<double, Q, Q> J;
    evaluate_with_jacobian(BorderSystem<n, 0>(model_, {}, C), r.q, f, J);
    Eigen::JacobiSVD<Eigen::Matrix<double, Q, Q>> svd(J, Eigen::ComputeFullV);
    const Eigen::Matrix<double, Q, 1> v = svd.matrixV().col(Q - 1);
    std::array<double, SingularFamily::N> z;
    for (int k = 0; k < Q; ++k) {
      z[k] = r.q[k];
      z[Q + k] = v(k);
    }
    z[2 * Q] = s.axis == 0 ? r.x : r.y;
    const auto sys = fam.make(s.axis, fixed, z);
    NewtonOptions no;
    no.damped = true;
    no.max_iterations = 60;
    const NewtonResult nr = newton(sys, z, no);
    SingularPoint sp;
    sp.id = int(rep_.singular_points.size());
    sp.branch = s.branch;
    sp.x = s.x;
    sp.y = s.y;
    sp.q.assign(s.q.begin(), s.q.end());
    sp.source = s.source;
    P2 at{s.x, s.y};
    at[s.axis] = z[2 * Q];
    const bool landed = nr.converged && std::hypot(at[0] - s.x, at[1] - s.y) < 0.5 && cables_pull(z.data());
    if (!landed) {
      rep_.singular_points.push_back(sp);
      rep_.notes.push_back("singular point " + std::to_string(sp.id) + " (" + s.source +
                           "): the augmented system did not converge; no singular curve traced from it");
      continue;
    }
    sp.on_curve = true;
    sp.x = at[0];
    sp.y = at[1];
    sp.q.assign(z.begin(), z.begin() + 2 * Q);
    rep_.singular_points.push_back(sp);
    // Already on a traced singular curve?
    bool known = false;
    for (const Arc& a : rep_.arcs) {
      if (a.kind != ConstraintKind::singular) continue;
      for (std::size_t k = 0; k + 1 < a.vertices.size() && !known; ++k)
        if (distance_to_segment(at, {a.vertices[k].x, a.vertices[k].y}, {a.vertices[k + 1].x, a.vertices[k + 1].y}) <
                opt_.step && q_distance(a.vertices[k].q, sp.q) < 0.1)
          known = true;
    }
    if (known) continue;
    Arc arc;
    arc.id = int(rep_.arcs.size());
    arc.branch = s.branch;
    arc.kind = ConstraintKind::singular;
    arc.leading = {{ConstraintKind::singular, 0}};
    arc.start = "singular " + std::to_string(sp.id);
    arc_leading_[arc.id] = {};
    const Vertex v0 = make_vertex(at[0], at[1], z.data(), 2 * Q, false, residual_of(sys, z));
    // Initial direction: the curve's tangent, either way.
    auto make = [&](double pp) { return fam.make(s.axis, pp, z); };
    const auto dz = parameter_derivative(make, fixed, z);
    P2 dir;
    dir[1 - s.axis] = 1.0;
    dir[s.axis] = dz(2 * Q);
    const double dn = std::hypot(dir[0], dir[1]);
    dir = {dir[0] / dn, dir[1] / dn};
    follow_both_ways(arc, v0, true, -1, [&](double sign, std::vector<Vertex>& out, int& end) {
      return follow(fam, z, s.axis, fixed, {sign * dir[0], sign * dir[1]}, arc.id, s.branch, {},
                    detail::StepRule::doubling, out, end, [](P2, const std::array<double, SingularFamily::N>&, int) {});
    });
    say("singular", "curve " + std::to_string(arc.id) + " from " + s.source + ": " + std::to_string(arc.vertices.size()) +
                        " vertices, stops " + to_string(arc.stop_forward) + " / " + to_string(arc.stop_backward));
    rep_.arcs.push_back(std::move(arc));
  }
}

}  // namespace catena::workspace::tracer6
