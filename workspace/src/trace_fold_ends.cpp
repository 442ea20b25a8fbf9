// Fold ends: where a singular curve stops at a constraint's bound, the end solved on the fold
// with that constraint as an equation; the one kernel normalisation per curve; the fold ends
// listed as end-points.
#include "tracer_internal.hpp"

namespace catena::workspace::tracer6 {

void Tracer::solve_fold_ends() {
  for (Arc& a : rep_.arcs) {
    if (a.kind != ConstraintKind::singular || a.closed || a.vertices.size() < 2) continue;
    for (bool back : {false, true}) {
      if ((back ? a.stop_forward : a.stop_backward).kind != StopKind::bound) continue;
      Vertex& v = back ? a.vertices.back() : a.vertices.front();
      // The constraint that stopped the curve: the one nearest its bound at the interpolated end.
      int c = -1;
      double best = -1e-3;
      for (int k = 0; k < int(cons_.size()); ++k)
        if (const double vk = violation(k, v.q.data()); vk > best) best = vk, c = k;
      if (c < 0) continue;  // stopped by Fx <= 0, not by a constraint
      FoldEnd6 sys;
      sys.model = &model_;
      sys.lim = cons_[c].lim;
      sys.z = opt_.z;
      double s2 = 0.0;
      for (int k = 0; k < Q; ++k) s2 += v.q[Q + k] * v.q[Q + k];
      for (int k = 0; k < Q; ++k) sys.c[k] = v.q[Q + k] / s2;
      std::array<double, FoldEnd6::N> u;
      std::copy(v.q.begin(), v.q.begin() + 2 * Q, u.begin());
      u[2 * Q] = v.x;
      u[2 * Q + 1] = v.y;
      NewtonOptions no;
      no.damped = true;
      no.max_iterations = 60;
      if (!newton(sys, u, no).converged || std::hypot(u[2 * Q] - v.x, u[2 * Q + 1] - v.y) > 0.01) {
        rep_.notes.push_back("singular curve " + std::to_string(a.id) + ": its end on " + to_string(cons_[c].lead.kind) + " " +
                             std::to_string(cons_[c].lead.cable) + " was not solved; the regions use the interpolated end");
        continue;
      }
      v.x = u[2 * Q];
      v.y = u[2 * Q + 1];
      v.q.assign(u.begin(), u.begin() + 2 * Q);
      v.residual = residual_of(sys, u);
      fold_ends_.push_back({a.id, back, c, v.x, v.y, v.q});
    }
  }
}

// verify/ proves the vertices of a singular curve with one normalisation c . v = 1 for the whole
// curve, c = v / |v|^2 at its middle vertex. The continuation renormalises at every step, so v
// drifts from it (by 6e-5 along the 520 N fold, far beyond verify's 1e-9 boxes). Rescale every v
// to the one normalisation (a multiple of a kernel vector is a kernel vector), and recompute each
// vertex's residual with that c: the singular system, or at a fold end the fold-end system.
void Tracer::normalise_kernels() {
  for (Arc& a : rep_.arcs) {
    if (a.kind != ConstraintKind::singular || a.vertices.empty()) continue;
    const std::vector<double> mid = a.vertices[a.vertices.size() / 2].q;
    if (mid.size() != std::size_t(2 * Q)) continue;
    double s = 0.0;
    for (int k = 0; k < Q; ++k) s += mid[Q + k] * mid[Q + k];
    if (!(s > 0.0)) continue;
    std::array<double, Q> c;
    for (int k = 0; k < Q; ++k) c[k] = mid[Q + k] / s;
    for (std::size_t i = 0; i < a.vertices.size(); ++i) {
      Vertex& v = a.vertices[i];
      if (v.q.size() != std::size_t(2 * Q)) continue;
      double cv = 0.0;
      for (int k = 0; k < Q; ++k) cv += c[k] * v.q[Q + k];
      if (!(cv > 0.0) || !std::isfinite(cv)) continue;
      for (int k = 0; k < Q; ++k) v.q[Q + k] /= cv;
      std::array<double, FoldEnd6::N> u;
      std::copy(v.q.begin(), v.q.end(), u.begin());
      u[FoldEnd6::X] = v.x;
      u[FoldEnd6::Y] = v.y;
      const FoldEnd* fe = fold_end_at(a.id, i);
      if (fe) {
        FoldEnd6 sys;
        sys.model = &model_;
        sys.lim = cons_[fe->constraint].lim;
        sys.z = opt_.z;
        sys.c = c;
        v.residual = residual_of(sys, u);
      } else {
        std::array<double, SingularFamily::N> w;
        std::copy(u.begin(), u.begin() + SingularFamily::N, w.begin());
        v.residual = residual_of(SingularSystem<n>(model_, Eigen::Vector3d(v.x, v.y, opt_.z), 0, c), w);
      }
    }
  }
}

const Tracer::FoldEnd* Tracer::fold_end_at(int arc, std::size_t k) const {
  for (const Arc& a : rep_.arcs) {
    if (a.id != arc) continue;
    for (const FoldEnd& fe : fold_ends_)
      if (fe.arc == arc && (fe.back ? k + 1 == a.vertices.size() : k == 0)) return &fe;
  }
  return nullptr;
}

// A fold end is a point of the slice with two conditions at once, the singular curve and the
// stopping constraint at its bound: the report lists it as an end-point with leading
// (singular, constraint) and q = (q, v) of the curve's end vertex, so that verify proves it on
// the fold-end system. Its one arc is the singular curve (the border arc passes through it).
void Tracer::record_fold_ends() {
  for (const FoldEnd& fe : fold_ends_) {
    Arc& a = rep_.arcs[std::size_t(fe.arc)];
    const Vertex& v = fe.back ? a.vertices.back() : a.vertices.front();
    EndPoint e;
    e.id = int(rep_.end_points.size());
    e.branch = a.branch;
    e.x = v.x;
    e.y = v.y;
    e.q = v.q;
    e.leading = {{ConstraintKind::singular, 0}, cons_[fe.constraint].lead};
    e.arcs = {a.id};
    e.used_as_start = false;
    rep_.end_points.push_back(e);
    a.end_points.push_back(e.id);
  }
}

}  // namespace catena::workspace::tracer6
