// The arcs' roles (n > 6): the local KKT sign at every vertex, the split of the arcs where it
// changes, and the classification of the faces of the arrangement (redundant_classify.hpp).
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "catena/robots/ideal.hpp"
#include "catena/robots/ik.hpp"
#include "catena/robots/redundant.hpp"
#include "redundant_classify.hpp"
#include "redundant_tracer.hpp"

namespace catena::workspace::redundant {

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

template void RedundantTracer<kCables>::split_by_kkt();
template void RedundantTracer<kCables>::classify();

}  // namespace catena::workspace::redundant
