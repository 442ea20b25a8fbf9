// Regions (Fig. 5): the faces of the arrangement of arcs and singular curves, classified by
// floating-point IK continuation (workspace/regions.cpp), with the tracer's geometry near folds.
#include "tracer_internal.hpp"

namespace catena::workspace::tracer6 {

void Tracer::regions() {
  RegionInput in;
  // Near a singular curve the regions are millimetres wide (the T = 520 N slice): the chords of
  // the border arcs (up to opt.step long, sagitta of millimetres) are refined there by plain
  // Newton on the arc's system, to chords of 2 mm. Figure geometry, not certified.
  std::vector<P2> fold_pts;
  for (const Arc& a : rep_.arcs)
    if (a.kind == ConstraintKind::singular)
      for (const Vertex& v : a.vertices) fold_pts.push_back({v.x, v.y});
  auto near_fold = [&](const P2& p0, const P2& p1) {
    for (const P2& f : fold_pts)
      if (distance_to_segment(f, p0, p1) < 0.05) return true;
    return false;
  };
  constexpr double chord = 0.002;
  for (const Arc& a : rep_.arcs) {
    Polyline p;
    std::vector<std::vector<double>> qs;
    const int c = arc_constraint(a.id);
    for (std::size_t k = 0; k < a.vertices.size(); ++k) {
      const Vertex& v = a.vertices[k];
      p.push_back({v.x, v.y});
      qs.push_back(v.q);
      if (c < 0 || k + 1 == a.vertices.size()) continue;
      const Vertex& w = a.vertices[k + 1];
      const double len = std::hypot(w.x - v.x, w.y - v.y);
      if (len <= chord || !near_fold({v.x, v.y}, {w.x, w.y})) continue;
      const int axis = std::fabs(w.x - v.x) >= std::fabs(w.y - v.y) ? 1 : 0;  // the free coordinate
      const int m = int(std::ceil(len / chord));
      for (int i = 1; i < m; ++i) {
        const double t = double(i) / m;
        std::array<double, Q + 1> zz;
        for (int j = 0; j < Q; ++j) zz[j] = v.q[j] + t * (w.q[j] - v.q[j]);
        const P2 pt{v.x + t * (w.x - v.x), v.y + t * (w.y - v.y)};
        zz[Q] = pt[axis];
        Eigen::Vector3d C(0.0, 0.0, opt_.z);
        C[1 - axis] = pt[1 - axis];
        if (!newton(BorderSystem<n, 1>(model_, {cons_[c].lim}, C, axis), zz).converged) continue;
        P2 r = pt;
        r[axis] = zz[Q];
        p.push_back(r);
        qs.push_back(std::vector<double>(zz.begin(), zz.begin() + Q));
      }
    }
    // Curves that stop at a bound end near, not on, the arc they meet: overshoot a little so that
    // the faces close. Singular curves whose end was solved on FoldEndSystem end on the arc.
    auto extend = [&](bool at_end) {
      if (p.size() < 2) return;
      for (const FoldEnd& fe : fold_ends_)
        if (fe.arc == a.id && fe.back == at_end) return;
      const P2 a0 = at_end ? p[p.size() - 2] : p[1];
      P2& b0 = at_end ? p.back() : p.front();
      const P2 t = unit_tangent(a0, b0);
      b0 = {b0[0] + 1e-3 * t[0], b0[1] + 1e-3 * t[1]};
    };
    if (a.stop_forward.kind == StopKind::bound) extend(true);
    if (a.stop_backward.kind == StopKind::bound) extend(false);
    in.curves.push_back(p);
    in.q.push_back(qs);
    in.curve_arc.push_back(a.id);
    in.singular.push_back(c < 0);
  }
  // A fold end is a vertex of the arc that touches the fold there (the same IK solution): insert
  // it into that arc's nearest segment, so that the singular curve and the arc share a node.
  for (const FoldEnd& fe : fold_ends_) {
    int best_c = -1;
    std::size_t best_k = 0;
    double best_d = 0.01;
    for (int ci = 0; ci < int(in.curves.size()); ++ci) {
      if (arc_constraint(in.curve_arc[ci]) != fe.constraint) continue;
      const Polyline& pl = in.curves[ci];
      for (std::size_t k = 0; k + 1 < pl.size(); ++k) {
        const double d = distance_to_segment({fe.x, fe.y}, pl[k], pl[k + 1]);
        if (d < best_d && q_distance(in.q[ci][k], fe.q) < 0.05) best_d = d, best_c = ci, best_k = k;
      }
    }
    if (best_c < 0) {
      rep_.notes.push_back("singular curve " + std::to_string(fe.arc) + ": no arc of " + to_string(cons_[fe.constraint].lead.kind) +
                           " " + std::to_string(cons_[fe.constraint].lead.cable) + " passes through its end");
      continue;
    }
    in.curves[best_c].insert(in.curves[best_c].begin() + best_k + 1, P2{fe.x, fe.y});
    in.q[best_c].insert(in.q[best_c].begin() + best_k + 1, std::vector<double>(fe.q.begin(), fe.q.begin() + Q));
  }
  in.feasible = [this](double, double, const std::vector<double>& qv) {
    if (!cables_pull(qv.data())) return false;
    for (int c = 0; c < int(cons_.size()); ++c)
      if (violation(c, qv.data()) > 0.0) return false;
    return true;
  };
  // Plain Newton along the segment in 5 cm steps. A solution is lost when Newton fails, jumps, or
  // det J_q changes sign: that is a crossing of the fold onto the other sheet, which near the fold
  // is only millimetres away in q.
  in.ik_from = [this](double x0, double y0, const std::vector<double>& q0, double x1, double y1,
                      std::vector<double>& q1) {
    Qv q;
    std::copy(q0.begin(), q0.begin() + Q, q.begin());
    const double d = std::hypot(x1 - x0, y1 - y0);
    const int m = std::max(1, int(std::ceil(d / 0.05)));
    double sign0 = 0.0;
    for (int k = 1; k <= m; ++k) {
      const double t = double(k) / m;
      const BorderSystem<n, 0> ik(model_, {}, Eigen::Vector3d(x0 + t * (x1 - x0), y0 + t * (y1 - y0), opt_.z));
      const Qv before = q;
      const NewtonResult r = newton(ik, q);
      if (!r.converged || q_distance(std::vector<double>(q.begin(), q.end()), std::vector<double>(before.begin(), before.end())) > 0.2)
        return false;
      Eigen::Matrix<double, Q, 1> f;
      Eigen::Matrix<double, Q, Q> J;
      evaluate_with_jacobian(ik, q, f, J);
      const double sg = J.partialPivLu().determinant() > 0.0 ? 1.0 : -1.0;
      if (sign0 == 0.0) sign0 = sg;
      else if (sg != sign0) return false;
    }
    q1.assign(q.begin(), q.end());
    return true;
  };
  in.sheet_sign = [this](double x, double y, const std::vector<double>& qv) {
    Qv q;
    std::copy(qv.begin(), qv.begin() + Q, q.begin());
    Eigen::Matrix<double, Q, 1> f;
    Eigen::Matrix<double, Q, Q> J;
    evaluate_with_jacobian(BorderSystem<n, 0>(model_, {}, Eigen::Vector3d(x, y, opt_.z)), q, f, J);
    return J.partialPivLu().determinant() > 0.0 ? 1 : -1;
  };
  // Seeds on both sheets next to a fold point: q +- a v for a few magnitudes a.
  in.fold_seeds = [](const std::vector<double>& qv) {
    std::vector<std::vector<double>> out;
    if (qv.size() < std::size_t(2 * Q)) return out;
    for (double a : {0.01, 0.1, 1.0, 10.0, 100.0})
      for (double s : {1.0, -1.0}) {
        std::vector<double> q(qv.begin(), qv.begin() + Q);
        for (int k = 0; k < Q; ++k) q[k] += s * a * qv[Q + k];
        out.push_back(q);
      }
    return out;
  };
  in.threads = opt_.threads;
  RegionOutput out = build_regions(in);
  rep_.regions = out.regions;
  rep_.union_area = out.union_area;
  rep_.counts["faces"] = out.faces;
  if (out.unreached > 0) {
    rep_.counts["faces_unreached"] = out.unreached;
    std::ostringstream os;
    os << "regions: " << out.unreached << " face(s), " << out.unreached_area
       << " m2 in all, that no IK continuation from their border reached (Newton lost, or the path crossed a fold "
          "of the IK, where a traced singular curve would split the face): neither inside nor outside, in no "
          "region and not in union_area";
    rep_.notes.push_back(os.str());
  }
  rep_.notes.push_back("regions: faces of the arrangement of all arcs and singular curves (border arcs refined to 2 mm "
                       "chords within 5 cm of a singular curve), classified by floating-point IK continuation from arc "
                       "vertices and from both sides of fold points, a sheet per sign of det J_q (not certified)");
}

}  // namespace catena::workspace::tracer6
