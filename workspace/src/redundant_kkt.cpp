// The stationary pieces of the border for n > 6 cables: see redundant_kkt.hpp.
#include "redundant_kkt.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <deque>
#include <optional>
#include <sstream>

#include "catena/interval/interval.hpp"
#include "catena/interval/jacobian.hpp"
#include "catena/robots/kkt_systems.hpp"
#include "catena/solvers/krawczyk.hpp"
#include "catena/solvers/newton.hpp"
#include "catena/workspace/geometry.hpp"

namespace catena::workspace::detail {

namespace {

// Where a piece starts: a point of the k-cable family (u of KktFamily<n, k>, as a vector) and the
// rule that picks the side: `dropped` (a constraint that left: go where it is below its bound) or
// `added` (a constraint that joined: go where its multiplier is positive).
struct Start {
  int k = 0;
  std::vector<int> cables;  // sorted constraint indices
  std::vector<double> u;
  int dropped = -1, added = -1;
  std::string origin;        // the arc's `start`
  Stop origin_event;         // its stop_backward
  int split = -1;            // index of the split point it comes from
};

// A refined split point of an (n - 5)-cable arc: lambda of `zero` (a constraint) is 0 there.
struct SplitPoint {
  int arc = -1;
  std::vector<int> cables;  // the arc's
  int zero = -1;            // the constraint whose multiplier vanishes
  std::vector<double> u;    // KktFamily<n, n - 5>
  double x = 0.0, y = 0.0;
  bool used = false;
};

template <int n>
class PieceTracer {
 public:
  static constexpr int K = n - 5, Q = 3 * n;

  PieceTracer(const StationaryInput& in, Report& rep, std::map<int, std::vector<int>>& leading,
              std::vector<std::vector<int>>& kkt)
      : in_(in), model_(*in.model), cons_(*in.cons), opt_(*in.opt), rep_(rep), leading_(leading), kkt_(kkt) {}

  void run();

 private:
  template <int k>
  KktFamily<n, k> family(const std::vector<int>& cables) const {
    KktFamily<n, k> f;
    f.model = &model_;
    f.z = opt_.z;
    f.scale = opt_.T;
    for (int j = 0; j < k; ++j) {
      f.limits[j] = cons_[cables[j]].lim;
      f.sign[j] = cons_[cables[j]].sign;
    }
    return f;
  }
  double violation(int c, const double* q) const { return cons_[c].sign * model_.limit_residual(cons_[c].lim, q); }
  bool is_tension(int c) const { return cons_[c].lead.kind == ConstraintKind::tension; }
  std::string cable_name(int c) const { return std::to_string(cons_[c].lead.cable); }
  void say(const std::string& m) const {
    if (in_.say) in_.say("stationary", m);
  }

  // The unit tangent of the family at u (kernel of its M x N Jacobian), scaled so that its pose
  // part has length 1. Empty when the kernel is not one-dimensional or the pose part vanishes.
  template <int k>
  std::optional<std::array<double, KktFamily<n, k>::N>> tangent(const KktFamily<n, k>& fam,
                                                                const std::array<double, KktFamily<n, k>::N>& u) const;
  void find_split_points();
  template <int k>
  void follow(const Start& s);
  template <int k>
  std::optional<std::array<double, KktFamily<n, k>::N>> refine(const KktEvent<n, k>& ev,
                                                               const std::array<double, KktFamily<n, k>::N>& a,
                                                               const std::array<double, KktFamily<n, k>::N>& b,
                                                               double t) const;
  bool piece_end_at(const std::vector<int>& cables, double x, double y) const;
  void dispatch(const Start& s);

  const StationaryInput& in_;
  const CdprModel& model_;
  const std::vector<Constraint>& cons_;
  const TraceOptions& opt_;
  Report& rep_;
  std::map<int, std::vector<int>>& leading_;
  std::vector<std::vector<int>>& kkt_;
  std::vector<SplitPoint> splits_;
  std::deque<Start> queue_;
  int first_piece_ = 0;
  long refused_splits_ = 0, unlinked_ = 0, krawczyk_ = 0, certified_ = 0, soc_failures_ = 0;
  long events_ = 0, events_certified_ = 0, shortened_ = 0;
  // The Krawczyk test of each vertex, run after the tracing (in parallel): the square system is
  // rebuilt from (arc, vertex, axis), KktFixed; an event vertex (where the piece starts, or stops
  // at a multiplier or a bound) on its KktEvent instead: `zero` >= 0 the multiplier that vanishes,
  // else `extra` >= 0 the constraint at its bound.
  struct Pending {
    int arc, vertex, axis;
    int zero = -1, extra = -1;
    bool event() const { return zero >= 0 || extra >= 0; }
  };
  std::vector<Pending> pending_;
};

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

// Split points: consecutive vertices of an (n - 5)-cable arc, one with every multiplier positive
// and one with mixed signs, bracket a zero of one lambda_j.
template <int n>
void PieceTracer<n>::find_split_points() {
  using F = KktFamily<n, K>;
  for (int a = 0; a < first_piece_; ++a) {
    const Arc& arc = rep_.arcs[a];
    const std::vector<int>& lead = leading_.at(arc.id);
    bool tension = int(lead.size()) == K;
    for (int c : lead) tension = tension && is_tension(c);
    if (!tension) continue;
    const F fam = family<K>(lead);
    const std::vector<int>& s = kkt_[a];
    for (std::size_t v = 0; v + 1 < arc.vertices.size(); ++v) {
      if (!((s[v] == 1 && s[v + 1] == -1) || (s[v] == -1 && s[v + 1] == 1))) continue;
      const Vertex& p0 = arc.vertices[v];
      const Vertex& p1 = arc.vertices[v + 1];
      const auto u0 = kkt_start(fam, p0.q.data(), p0.x, p0.y);
      const auto u1 = kkt_start(fam, p1.q.data(), p1.x, p1.y);
      const auto l0 = kkt_lambdas<n, K>(u0), l1 = kkt_lambdas<n, K>(u1);
      // The positive side's multipliers are all > 0: the one that changes sign is the
      // smallest on the other side.
      int j = -1;
      for (int i = 0; i < K; ++i)
        if ((l0[i] > 0) != (l1[i] > 0) && (j < 0 || std::min(l0[i], l1[i]) < std::min(l0[j], l1[j]))) j = i;
      if (j < 0) {
        ++refused_splits_;
        continue;
      }
      KktEvent<n, K> ev;
      ev.fam = fam;
      ev.zero = j;
      const auto u = refine(ev, u0, u1, l0[j] / (l0[j] - l1[j]));
      if (!u) {
        ++refused_splits_;
        rep_.notes.push_back("stationary pieces: the split of arc " + std::to_string(arc.id) + " near (" +
                             std::to_string(p0.x) + ", " + std::to_string(p0.y) + ") did not refine (not followed)");
        continue;
      }
      bool dup = false;
      for (const SplitPoint& o : splits_)
        dup = dup || (o.cables == lead && std::hypot(o.x - (*u)[F::X], o.y - (*u)[F::Y]) < 1e-6);
      if (dup) continue;
      splits_.push_back({arc.id, lead, lead[j], std::vector<double>(u->begin(), u->end()), (*u)[F::X], (*u)[F::Y]});
    }
  }
}

template <int n>
bool PieceTracer<n>::piece_end_at(const std::vector<int>& cables, double x, double y) const {
  for (std::size_t a = first_piece_; a < rep_.arcs.size(); ++a) {
    if (leading_.at(rep_.arcs[a].id) != cables) continue;
    const auto& vs = rep_.arcs[a].vertices;
    if (vs.empty()) continue;
    for (const Vertex* v : {&vs.front(), &vs.back()})
      if (std::hypot(v->x - x, v->y - y) < 1e-6) return true;
  }
  return false;
}

template <int n>
void PieceTracer<n>::dispatch(const Start& s) {
  if (int(rep_.arcs.size()) >= opt_.max_arcs + first_piece_) {
    rep_.notes.push_back("stationary pieces: stopped at max_arcs; the piece (" + s.origin + ") is not followed");
    return;
  }
  if constexpr (K - 1 >= 1)
    if (s.k == K - 1) return follow<K - 1>(s);
  if constexpr (K - 2 >= 1)
    if (s.k == K - 2) return follow<K - 2>(s);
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
                               for (int m : more) t += (t.empty() ? "" : ",") + cable_name(m);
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
void PieceTracer<n>::run() {
  first_piece_ = int(rep_.arcs.size());
  find_split_points();
  for (std::size_t i = 0; i < splits_.size(); ++i) {
    const SplitPoint& sp = splits_[i];
    if (sp.used) continue;
    // The (n - 6)-cable family at the split point: the arc's point without the vanishing cable.
    Start s;
    s.k = K - 1;
    using F = KktFamily<n, K>;
    std::array<double, F::N> u;
    std::copy(sp.u.begin(), sp.u.end(), u.begin());
    const auto l = kkt_lambdas<n, K>(u);
    std::vector<double> lam;
    for (int j = 0; j < K; ++j)
      if (sp.cables[j] != sp.zero) {
        s.cables.push_back(sp.cables[j]);
        lam.push_back(l[j]);
      }
    s.u.assign(u.begin(), u.begin() + F::LAM);
    for (std::size_t j = 1; j < lam.size(); ++j) s.u.push_back(lam[j]);
    s.dropped = sp.zero;
    s.origin = "split of arc " + std::to_string(sp.arc) + " (cable " + cable_name(sp.zero) + ")";
    s.origin_event = {StopKind::split};
    s.split = int(i);
    splits_[i].used = true;
    if (piece_end_at(s.cables, sp.x, sp.y)) continue;
    dispatch(s);
    while (!queue_.empty()) {
      const Start nx = queue_.front();
      queue_.pop_front();
      if (!piece_end_at(nx.cables, nx.u[Q], nx.u[Q + 1])) dispatch(nx);
    }
  }
  // Krawczyk at every vertex: on the square system with the coordinate of the vertex's step fixed
  // (KktFixed: a point of the piece), or at an event point on its KktEvent (x and y free: the
  // point where the multiplier vanishes or the constraint reaches its bound, on the piece).
  std::vector<char> ok(pending_.size(), 0);
#pragma omp parallel for schedule(dynamic) num_threads(std::max(1, opt_.threads)) if (opt_.threads > 1)
  for (int i = 0; i < int(pending_.size()); ++i) {
    const Pending& p = pending_[i];
    const Arc& arc = rep_.arcs[p.arc];
    const Vertex& v = arc.vertices[p.vertex];
    const std::vector<int>& cables = leading_.at(arc.id);
    auto prove = [&](auto fam) {
      using F = decltype(fam);
      constexpr int k = F::L + 1;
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
    };
    if constexpr (K - 1 >= 1)
      if (int(cables.size()) == K - 1) ok[i] = prove(family<K - 1>(cables));
    if constexpr (K - 2 >= 1)
      if (int(cables.size()) == K - 2) ok[i] = prove(family<K - 2>(cables));
  }
  for (std::size_t i = 0; i < pending_.size(); ++i) {
    rep_.arcs[pending_[i].arc].vertices[pending_[i].vertex].certified = ok[i];
    certified_ += ok[i];
    events_ += pending_[i].event();
    events_certified_ += pending_[i].event() && ok[i];
  }
  krawczyk_ = long(pending_.size());
  long pieces = long(rep_.arcs.size()) - first_piece_, vertices = 0, by_k[3] = {0, 0, 0};
  for (std::size_t a = first_piece_; a < rep_.arcs.size(); ++a) {
    vertices += long(rep_.arcs[a].vertices.size());
    by_k[std::min<std::size_t>(rep_.arcs[a].leading.size(), 2)]++;
  }
  long unused = 0;
  for (const SplitPoint& sp : splits_) unused += !sp.used;
  rep_.counts["stationary_pieces"] = pieces;
  rep_.counts["stationary_pieces_2"] = by_k[2];
  rep_.counts["stationary_pieces_1"] = by_k[1];
  rep_.counts["stationary_vertices"] = vertices;
  rep_.counts["stationary_krawczyk"] = krawczyk_;
  rep_.counts["stationary_certified_vertices"] = certified_;
  rep_.counts["stationary_split_points"] = long(splits_.size());
  rep_.counts["stationary_refused_splits"] = refused_splits_;
  rep_.counts["stationary_unlinked"] = unlinked_;
  rep_.counts["stationary_second_order_failures"] = soc_failures_;
  rep_.counts["stationary_event_vertices"] = events_;
  rep_.counts["stationary_event_certified"] = events_certified_;
  rep_.counts["stationary_shortened_event_steps"] = shortened_;
  rep_.notes.push_back(
      "stationary pieces (leading with fewer than n - 5 cables): from each split point of an arc (a multiplier through "
      "0) the border follows the KKT points with the other cables at T; vertices proven by Krawczyk one by one, "
      "event points (start, multiplier, bound) on their KktEvent system (x and y free); the second-order condition "
      "checked in floating point only");
}

}  // namespace

template <int n>
void trace_stationary_pieces(const StationaryInput& in, Report& rep, std::map<int, std::vector<int>>& leading,
                             std::vector<std::vector<int>>& kkt) {
  PieceTracer<n>(in, rep, leading, kkt).run();
}

template void trace_stationary_pieces<8>(const StationaryInput&, Report&, std::map<int, std::vector<int>>&,
                                         std::vector<std::vector<int>>&);

}  // namespace catena::workspace::detail
