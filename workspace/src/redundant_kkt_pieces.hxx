// Private: the k-templated members of the stationary pieces' tracer (redundant_kkt_pieces.hpp):
// the family's tangent, the refinement of an event, the following of a piece and its Krawczyk
// test. Included by the files that instantiate them.
#pragma once

#include <Eigen/QR>
#include <algorithm>
#include <cmath>

#include "catena/interval/interval.hpp"
#include "catena/interval/jacobian.hpp"
#include "catena/solvers/krawczyk.hpp"
#include "catena/solvers/newton.hpp"
#include "catena/workspace/geometry.hpp"
#include "redundant_kkt_pieces.hpp"

namespace catena::workspace::detail::pieces {

template <int n>
template <int k>
std::optional<std::array<double, KktFamily<n, k>::N>> PieceTracer<n>::tangent(
    const KktFamily<n, k>& fam, const std::array<double, KktFamily<n, k>::N>& u) const {
  using F = KktFamily<n, k>;
  Eigen::Matrix<double, F::M, 1> f;
  Eigen::Matrix<double, F::M, F::N> J;
  evaluate_with_jacobian(fam, u, f, J);
  // Columns scaled to O(1) unknowns (forces, multipliers): the kernel direction is the same.
  Eigen::Matrix<double, F::N, 1> s;
  for (int c = 0; c < F::N; ++c) s(c) = std::max(std::fabs(u[c]), c < Q && c % 3 != 2 ? 10.0 : 1.0);
  const Eigen::Matrix<double, F::M, F::N> Js = J * s.asDiagonal();
  const Eigen::ColPivHouseholderQR<Eigen::Matrix<double, F::N, F::M>> qr(Js.transpose());
  const auto& R = qr.matrixQR();
  if (!(std::fabs(R(F::M - 1, F::M - 1)) > 1e-10 * std::fabs(R(0, 0)))) return std::nullopt;
  Eigen::Matrix<double, F::N, 1> t = Eigen::Matrix<double, F::N, 1>::Zero();
  t(F::N - 1) = 1.0;
  t = qr.householderQ() * t;
  t = t.cwiseProduct(s);
  const double pn = std::hypot(t(F::X), t(F::Y));
  if (!(pn > 1e-12 * t.template lpNorm<Eigen::Infinity>())) return std::nullopt;
  std::array<double, F::N> out;
  for (int c = 0; c < F::N; ++c) out[c] = t(c) / pn;
  return out;
}

template <int n>
template <int k>
std::optional<std::array<double, KktFamily<n, k>::N>> PieceTracer<n>::refine(
    const KktEvent<n, k>& ev, const std::array<double, KktFamily<n, k>::N>& a,
    const std::array<double, KktFamily<n, k>::N>& b, double t) const {
  using F = KktFamily<n, k>;
  std::array<double, F::N> u;
  for (int c = 0; c < F::N; ++c) u[c] = a[c] + t * (b[c] - a[c]);
  NewtonOptions no;
  no.damped = true;
  no.max_iterations = 40;
  const NewtonResult nr = newton(ev, u, no);
  if (!nr.converged || !(nr.residual <= 1e-9)) return std::nullopt;
  const double seg = std::hypot(b[F::X] - a[F::X], b[F::Y] - a[F::Y]);
  const double d = std::hypot(u[F::X] - a[F::X], u[F::Y] - a[F::Y]);
  if (!(d <= 2.0 * seg + 1e-6)) return std::nullopt;
  return u;
}

template <int n>
template <int k>
void PieceTracer<n>::follow(const Start& s) {
  using F = KktFamily<n, k>;
  using Fix = KktFixed<n, k>;
  constexpr int N = F::N;
  const F fam = family<k>(s.cables);
  std::array<double, N> u;
  std::copy(s.u.begin(), s.u.end(), u.begin());
  // The side: along the tangent where the dropped constraint decreases / the added multiplier grows.
  auto t0 = tangent(fam, u);
  Arc arc;
  arc.id = int(rep_.arcs.size());
  arc.branch = 0;
  arc.kind = ConstraintKind::tension;
  for (int c : s.cables) arc.leading.push_back(cons_[c].lead);
  arc.start = s.origin;
  arc.stop_backward = s.origin_event;
  std::vector<int> signs;
  // At an event vertex one multiplier is 0 by construction (the cable that joins or leaves).
  auto lambdas_ok = [&](const std::array<double, N>& w, bool event) {
    for (double l : kkt_lambdas<n, k>(w))
      if (!(l > (event ? -1e-9 : 0.0))) return false;
    return true;
  };
  auto soc = [&](const std::array<double, N>& w) { return kkt_reduced_hessian_min(fam, w); };
  auto residual = [&](const std::array<double, N>& w) {
    double r = 0.0;
    for (double v : evaluate(fam, w)) r = std::max(r, std::isfinite(v) ? std::fabs(v) : INFINITY);
    return r;
  };
  auto add_vertex = [&](const std::array<double, N>& w, int axis, bool certify, bool event = false, int zero = -1,
                        int extra = -1) {
    Vertex v;
    v.x = w[F::X];
    v.y = w[F::Y];
    for (int c = 0; c < N; ++c)
      if (c != F::X && c != F::Y) v.q.push_back(w[c]);
    v.residual = residual(w);
    const double h = soc(w);
    const bool ok = lambdas_ok(w, event) && h > 0.0;
    soc_failures_ += !(h > 0.0);
    signs.push_back(ok ? 1 : -1);
    if (certify && opt_.certified) pending_.push_back({arc.id, int(arc.vertices.size()), axis, zero, extra});
    arc.vertices.push_back(std::move(v));
  };
  auto finish = [&](const Stop& stop) {
    arc.stop_forward = stop;
    say("piece " + std::to_string(arc.id) + " (" + std::to_string(k) + " cables): " +
        std::to_string(arc.vertices.size()) + " vertices, " + arc.start + " -> " + to_string(stop));
    leading_[arc.id] = s.cables;
    kkt_.push_back(signs);
    rep_.arcs.push_back(std::move(arc));
  };
  // The event point where the piece starts: the dropped constraint at its bound, or the added
  // constraint's multiplier at 0 (KktEvent<n, k>, x and y free).
  {
    int zero = -1, extra = -1;
    if (s.dropped >= 0) extra = s.dropped;
    else if (s.added >= 0) zero = int(std::find(s.cables.begin(), s.cables.end(), s.added) - s.cables.begin());
    add_vertex(u, 0, extra >= 0 || (zero >= 0 && zero < k), true, zero, extra);
  }
  if (!t0) return finish({StopKind::singular});
  double side = 1.0;
  {
    const double hprobe = 1e-4;
    std::array<double, N> up;
    for (int c = 0; c < N; ++c) up[c] = u[c] + hprobe * (*t0)[c];
    if (s.dropped >= 0) {
      side = violation(s.dropped, up.data()) - violation(s.dropped, u.data()) < 0.0 ? 1.0 : -1.0;
    } else if (s.added >= 0) {
      const int ja = int(std::find(s.cables.begin(), s.cables.end(), s.added) - s.cables.begin());
      side = kkt_lambdas<n, k>(up)[ja] - kkt_lambdas<n, k>(u)[ja] > 0.0 ? 1.0 : -1.0;
    }
  }
  P2 dir{side * (*t0)[F::X], side * (*t0)[F::Y]};
  const double hmax = opt_.step, hmin = std::max(opt_.step_min, 1e-7);
  double h = std::min(hmax, 0.05);
  Polyline path{{u[F::X], u[F::Y]}};
  const std::vector<double> q_first(u.begin(), u.begin() + Q);
  NewtonOptions no;
  no.max_iterations = 15;
  no.step_tolerance = 1e-13;
  for (int it = 0; it < opt_.max_vertices; ++it) {
    const auto t = tangent(fam, u);
    if (!t) {
      rep_.singular_points.push_back({int(rep_.singular_points.size()), 0, u[F::X], u[F::Y],
                                      std::vector<double>(u.begin(), u.begin() + Q), "piece " + std::to_string(arc.id),
                                      false});
      return finish({StopKind::singular});
    }
    const double sg = (*t)[F::X] * dir[0] + (*t)[F::Y] * dir[1] < 0.0 ? -1.0 : 1.0;
    const int axis = std::fabs((*t)[F::X]) >= std::fabs((*t)[F::Y]) ? 0 : 1;
    std::optional<std::array<double, N>> next;
    int iters = 0;
    for (; h >= hmin; h *= 0.5) {
      std::array<double, N> up;
      for (int c = 0; c < N; ++c) up[c] = u[c] + sg * h * (*t)[c];
      const Fix sys{fam, axis, up[axis == 0 ? F::X : F::Y]};
      std::array<double, Fix::N> w = sys.reduce(up);
      const NewtonResult nr = newton(sys, w, no);
      if (!nr.converged || !(nr.residual <= 1e-9)) continue;
      const std::array<double, N> un = sys.expand(w);
      // No jump to another sheet: the corrector moves the point much less than the step.
      double jump = 0.0, moved = 0.0;
      for (int c = 0; c < Q; ++c) {
        const double d = std::max(std::fabs(u[c]), c % 3 == 2 ? 1.0 : 10.0);
        jump = std::max(jump, std::fabs(un[c] - up[c]) / d);
        moved = std::max(moved, std::fabs(up[c] - u[c]) / d);
      }
      const double pj = std::hypot(un[F::X] - up[F::X], un[F::Y] - up[F::Y]);
      if (jump > 0.3 * moved + 1e-6 || pj > 0.3 * h) continue;
      bool pulls = true;
      for (int i = 0; i < n; ++i) pulls = pulls && un[3 * i] > 0.0 && un[3 * i + 2] > 0.0;
      if (!pulls) continue;
      next = un;
      iters = nr.iterations;
      break;
    }
    if (!next) {
      rep_.singular_points.push_back({int(rep_.singular_points.size()), 0, u[F::X], u[F::Y],
                                      std::vector<double>(u.begin(), u.begin() + Q), "piece " + std::to_string(arc.id),
                                      false});
      return finish({StopKind::singular});
    }
    const std::array<double, N>& un = *next;
    // Events between u and un: a multiplier reaching 0, another constraint reaching its bound.
    const auto la = kkt_lambdas<n, k>(u), lb = kkt_lambdas<n, k>(un);
    int ev_lambda = -1, ev_cons = -1;
    double ev_t = 2.0;
    for (int j = 0; j < k; ++j)
      if (la[j] > 0.0 && !(lb[j] > 0.0)) {
        const double tt = la[j] / (la[j] - lb[j]);
        if (tt < ev_t) ev_t = tt, ev_lambda = j, ev_cons = -1;
      }
    for (int c = 0; c < int(cons_.size()); ++c) {
      if (std::find(s.cables.begin(), s.cables.end(), c) != s.cables.end()) continue;
      const double vb = violation(c, un.data());
      if (!(vb > 0.0)) continue;
      const double va = std::min(violation(c, u.data()), 0.0);
      const double tt = va == vb ? 1.0 : va / (va - vb);
      if (tt < ev_t) ev_t = tt, ev_cons = c, ev_lambda = -1;
    }
    if (ev_lambda >= 0 || ev_cons >= 0) {
      KktEvent<n, k> ev;
      ev.fam = fam;
      ev.zero = ev_lambda;
      if (ev_cons >= 0) {
        ev.extra = cons_[ev_cons].lim;
        ev.sign_extra = cons_[ev_cons].sign;
      }
      const auto ue = refine(ev, u, un, ev_t);
      if (!ue && h >= 4.0 * hmin) {
        // Newton from the linear guess did not reach the event (a multiplier that falls steeply
        // just before its zero, piece 72 of the COGIRO slice): a shorter step towards it.
        h *= 0.25;
        ++shortened_;
        continue;
      }
      if (!ue) {
        add_vertex(un, axis, true);
        rep_.notes.push_back("stationary piece " + std::to_string(arc.id) + ": an event near (" +
                             std::to_string(un[F::X]) + ", " + std::to_string(un[F::Y]) + ") did not refine");
        return finish({StopKind::lost});
      }
      add_vertex(*ue, axis, true, true, ev_lambda, ev_cons);
      std::vector<double> uv(ue->begin(), ue->end());
      const std::string here = " of arc " + std::to_string(arc.id);
      if (ev_lambda >= 0) {
        const int c = s.cables[ev_lambda];
        if constexpr (k - 1 >= 1) {
          // The (k - 1)-cable family: the same point without cable c and its multiplier.
          Start nx;
          nx.k = k - 1;
          for (int j = 0; j < k; ++j)
            if (j != ev_lambda) nx.cables.push_back(s.cables[j]);
          const auto l = kkt_lambdas<n, k>(*ue);
          std::vector<double> lam;
          for (int j = 0; j < k; ++j)
            if (j != ev_lambda) lam.push_back(l[j]);
          nx.u.assign(ue->begin(), ue->begin() + F::LAM);
          for (std::size_t j = 1; j < lam.size(); ++j) nx.u.push_back(lam[j]);
          nx.dropped = c;
          nx.origin = "multiplier" + here + " (cable " + cable_name(c) + ")";
          nx.origin_event = {StopKind::multiplier};
          queue_.push_back(nx);
        } else {
          rep_.notes.push_back("stationary piece " + std::to_string(arc.id) +
                               ": the multiplier of its only cable cannot vanish (sum 1)");
        }
        return finish({StopKind::multiplier});
      }
      const int c = ev_cons;
      if (!is_tension(c)) return finish({StopKind::bound});
      const Stop stop{StopKind::cable_at_T, cons_[c].lead.cable};
      // The (k + 1)-cable family at this point, lambda_c = 0.
      std::vector<int> more = s.cables;
      more.push_back(c);
      std::sort(more.begin(), more.end());
      if (k + 1 == K) {
        for (SplitPoint& sp : splits_)
          if (sp.cables == more && sp.zero == c && std::hypot(sp.x - (*ue)[F::X], sp.y - (*ue)[F::Y]) < 1e-5) {
            sp.used = true;
            return finish({StopKind::cable_at_T, stop.cable, sp.arc});
          }
        ++unlinked_;
        rep_.notes.push_back("stationary piece " + std::to_string(arc.id) + " meets the arc of cables " +
                             [&] {
                               std::string t;
                               for (int m : more) {
                                 if (!t.empty()) t += ',';
                                 t += cable_name(m);
                               }
                               return t;
                             }() +
                             " at (" + std::to_string((*ue)[F::X]) + ", " + std::to_string((*ue)[F::Y]) +
                             ") where no traced arc splits: that arc's outer part is not traced");
        return finish({StopKind::cable_at_T, stop.cable, -1, true});
      }
      if constexpr (k + 1 < K) {
        if (!piece_end_at(more, (*ue)[F::X], (*ue)[F::Y])) {
          using G = KktFamily<n, k + 1>;
          const G gam = family<k + 1>(more);
          const auto ug = kkt_start(gam, ue->data(), (*ue)[F::X], (*ue)[F::Y]);
          Start nx;
          nx.k = k + 1;
          nx.cables = more;
          nx.u.assign(ug.begin(), ug.end());
          nx.added = c;
          nx.origin = "cable " + cable_name(c) + " at T" + here;
          nx.origin_event = stop;
          queue_.push_back(nx);
        }
      }
      return finish(stop);
    }
    add_vertex(un, axis, true);
    const P2 pn{un[F::X], un[F::Y]};
    if (!(soc(un) > 0.0)) return finish({StopKind::singular});
    if (closes_loop(path, pn, 0.75 * h) &&
        [&] {
          double d = 0.0;
          for (int c = 0; c < Q; ++c) d = std::max(d, std::fabs(un[c] - q_first[c]) / std::max(std::fabs(q_first[c]), 1.0));
          return d < 0.05;
        }()) {
      arc.closed = true;
      return finish({StopKind::closed});
    }
    dir = unit_tangent(path.back(), pn);
    path.push_back(pn);
    u = un;
    if (std::hypot(pn[0] - opt_.start_x, pn[1] - opt_.start_y) > opt_.range) return finish({StopKind::range});
    if (iters <= 4) h = std::min(1.5 * h, hmax);
  }
  finish({StopKind::steps});
}

template <int n>
template <int k>
bool PieceTracer<n>::prove(const Pending& p) const {
  const Arc& arc = rep_.arcs[p.arc];
  const Vertex& v = arc.vertices[p.vertex];
  using F = KktFamily<n, k>;
  const F fam = family<k>(leading_.at(arc.id));
  std::array<double, F::N> u{};
  for (int c = 0, j = 0; c < F::N; ++c) u[c] = c == F::X ? v.x : c == F::Y ? v.y : v.q[j++];
  if (p.event()) {
    KktEvent<n, k> ev;
    ev.fam = fam;
    ev.zero = p.zero;
    if (p.zero < 0) {
      ev.extra = cons_[p.extra].lim;
      ev.sign_extra = cons_[p.extra].sign;
    }
    return verify_root<Interval>(ev, u).certified();
  }
  const KktFixed<n, k> sys{fam, p.axis, p.axis == 0 ? v.x : v.y};
  return verify_root<Interval>(sys, sys.reduce(u)).certified();
}

}  // namespace catena::workspace::detail::pieces
