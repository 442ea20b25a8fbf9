// III-A, extremal poses: the IK solutions at the start pose (certified enumeration) and, for
// each, the motions along x+, x-, y+, y- until a constraint reaches its bound.
#include "tracer_internal.hpp"

namespace catena::workspace::tracer6 {

std::vector<Qv> Tracer::start_solutions() {
  std::vector<Qv> sols;
  const Eigen::Vector3d C(opt_.start_x, opt_.start_y, opt_.z);
  if (!opt_.certified || opt_.ideal) {
    // The enumeration is for sagging cables and proves what it returns; --float and the
    // ideal-cable model start from the floating-point IK's one solution instead.
    if (auto q = float_ik(model_, opt_.start_x, opt_.start_y, opt_.z)) sols.push_back(*q);
    rep_.notes.push_back(std::string("IK at the start pose: one floating-point solution (Newton from the "
                                     "ideal-cable solution, ") +
                         (opt_.ideal ? "ideal-cable model" : "--float") +
                         "), not a certified enumeration of all solutions");
    return sols;
  }
  IkEnumerationOptions eo;
  eo.L_max = length_bound(rep_.slice);
  eo.threads = opt_.threads;
  say("extremal", "enumerating the IK solutions at the start pose (L0 <= " + std::to_string(eo.L_max) + " m)");
  const IkEnumeration en = enumerate_ik(model_, C, opt_.T, eo);
  for (const CertifiedIk& s : en.solutions) sols.push_back(s.q);
  rep_.counts["ik_certified"] = long(en.solutions.size());
  rep_.counts["ik_undecided"] = long(en.undecided.size());
  rep_.timings["ik_enumeration"] = en.stats.seconds;
  std::ostringstream os;
  os << "IK at the start pose: certified enumeration (L0 <= " << eo.L_max << " m, " << en.stats.boxes
     << " boxes): " << en.solutions.size() << " certified solution(s), one branch each (from the Newton point "
     << "of its certified box), " << en.undecided.size() << " undecided box(es)";
  if (en.stats.truncated) os << "; the search was truncated at max_boxes, so solutions may be missing";
  rep_.notes.push_back(os.str());
  for (std::size_t k = 0; k < en.undecided.size(); ++k) {
    const UndecidedIk& u = en.undecided[k];
    std::ostringstream ou;
    ou << "IK undecided box " << k << " at the start pose (" << u.reason << "): L0 in";
    for (int i = 0; i < n; ++i) ou << " [" << u.box[3 * i + 2].lo() << ", " << u.box[3 * i + 2].hi() << "]";
    ou << "; no branch traced from it";
    rep_.notes.push_back(ou.str());
  }
  return sols;
}

void Tracer::extremal_search(int branch, const Qv& q0, int axis, double sign, std::vector<Extremal>& out,
                             std::vector<Seed>& seeds) {
  const std::string dir = std::string(axis == 0 ? "x" : "y") + (sign > 0 ? "+" : "-");
  const double fixed = axis == 0 ? opt_.start_y : opt_.start_x;
  auto make = [&](double p) {
    Eigen::Vector3d C(0.0, 0.0, opt_.z);
    C[axis] = p;
    C[1 - axis] = fixed;
    return BorderSystem<n, 0>(model_, {}, C);
  };
  double p = axis == 0 ? opt_.start_x : opt_.start_y;
  const double p0 = p;
  Qv q = q0;
  double eps = opt_.step * 0.25;
  const std::vector<double> floor = q_floor(0);
  bool all_certified = true;
  Eigen::Matrix<double, Q, 1> dq_prev = Eigen::Matrix<double, Q, 1>::Zero();
  double p_prev = p;
  while (std::fabs(p - p0) < opt_.range) {
    const auto dq = parameter_derivative(make, p, q);
    Eigen::Matrix<double, Q, 1> d2;
    const bool have_d2 = p != p_prev;
    if (have_d2) d2 = (dq - dq_prev) / (p - p_prev);
    dq_prev = dq;
    p_prev = p;
    const StepResult<Q> st = continuation_step(make, p, q, dq, sign * eps, floor, sopt_, have_d2 ? &d2 : nullptr);
    tests_ += st.tests;
    if (!st.ok) {
      Seed s{branch, axis == 0 ? p : fixed, axis == 0 ? fixed : p, q, axis, "extremal search " + dir, sign};
      seeds.push_back(s);
      return;
    }
    all_certified = all_certified && st.certified;
    if (auto hit = first_violated(q.data(), st.z.data(), std::set<int>{})) {
      const auto [c, t] = *hit;
      // Land on the arc of constraint c with the moving coordinate free.
      std::array<double, Q + 1> z;
      for (int k = 0; k < Q; ++k) z[k] = q[k] + t * (st.z[k] - q[k]);
      z[Q] = p + t * st.eps;
      Eigen::Vector3d C(0.0, 0.0, opt_.z);
      C[1 - axis] = fixed;
      const BorderSystem<n, 1> arc(model_, {cons_[c].lim}, C, axis);
      NewtonOptions no;
      no.damped = true;
      const NewtonResult nr = newton(arc, z, no);
      bool ok = nr.converged && cables_pull(z.data());
      for (int o = 0; ok && o < int(cons_.size()); ++o)
        if (o != c && violation(o, z.data()) > 1e-9) ok = false;
      if (ok) {
        KantorovichOptions ko;
        ko.scale = unknown_scale(z, q_floor(1));
        const bool cert = opt_.certified && kantorovich(arc, z, ko).certified();
        ++tests_;
        out.push_back({branch, {c}, z, axis, fixed, dir, cert && all_certified});
      } else {
        rep_.notes.push_back("extremal search " + dir + " on branch " + std::to_string(branch) +
                             ": Newton did not land on the arc of " + to_string(cons_[c].lead.kind) + " " +
                             std::to_string(cons_[c].lead.cable));
      }
      return;
    }
    if (!cables_pull(st.z.data())) return;
    q = st.z;
    p += st.eps;
    eps = next_step(st.eps, st.tests, opt_.step);
    if (!opt_.certified) eps = opt_.step;
  }
}

}  // namespace catena::workspace::tracer6
