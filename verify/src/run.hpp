// The verifier's passes over a report, templated on the interval scalar: point items in
// parallel, then arc pieces in parallel (they need the vertex boxes), then arcs.
#pragma once

#include <atomic>
#include <cstdio>
#include <cstdlib>

#include "catena/report/cancelled.hpp"
#include "catena/robots/kkt_systems.hpp"
#include "items.hpp"
#include "catena/verify/multipliers.hpp"

namespace catena::verify::detail {

template <class I, int n>
struct Runner {
  static constexpr int kQ = 3 * n;      // IK unknowns
  static constexpr int kLead = n - 5;   // leading constraints of an arc
  using ArcFam = ArcFamilyN<n>;
  using CrossSys = CrossingSystem<n>;
  using ArcBox = Box<I, ArcFam::N>;
  using SingBox = Box<I, SingularFamily::N>;

  const Context& ctx;
  const workspace::Report& rep;
  explicit Runner(const Context& c) : ctx(c), rep(*c.report) {}

  // Per arc vertex: the certified box in the arc family's layout.
  struct VertexState {
    bool certified = false;
    double radius = 0.0;  // |true - reported| in x, y
    std::vector<I> box;  // family layout (3n + 2, or 38 on a singular curve)
    std::vector<double> w;
    // A stationary piece's end vertex proven as an event with one more constraint at its bound
    // (KktEvent, zero < 0): that constraint, which the adjacent piece proves monotone.
    std::optional<Limit> event;
  };
  std::vector<std::vector<VertexState>> vstate;

  // Stationary pieces (n > 6): k < n - 5 leading constraints, the curve of KktFamily<n, k>.
  static constexpr int kK2 = n >= 8 ? 2 : 1;
  using Stat1 = KktFamily<n, 1>;
  using Stat2 = KktFamily<n, kK2>;

  struct ArcInfo {
    bool singular = false;
    int stationary = 0;  // n > 6: k < n - 5 leading constraints (0: an arc of n - 5)
    std::vector<Limit> limits;  // the arc's leading constraints (n - 5, or k)
    ArcFam arc;
    SingularFamily sing;
    Stat1 st1;
    Stat2 st2;
    std::string bad;  // why the arc cannot be verified at all
  };
  std::vector<ArcInfo> arcs;

  void scope() const {
    if (ctx.mpfr_bits > 0) MpfrInterval::set_default_precision(ctx.mpfr_bits);
  }

  ArcInfo arc_info(const workspace::Arc& a) const {
    ArcInfo info;
    info.arc.model = info.sing.model = &ctx.model;
    info.arc.z = info.sing.z = ctx.z;
    if (a.leading.size() == 1 && a.leading[0].kind == workspace::ConstraintKind::singular) {
      if constexpr (n != 6) {
        info.bad = "singular curves of robots with more than 6 cables are not verified";
        return info;
      }
      info.singular = true;
      // One normalisation c = v / |v|^2 for the whole curve, from its middle vertex.
      const workspace::Vertex& v = a.vertices.empty() ? workspace::Vertex{} : a.vertices[a.vertices.size() / 2];
      if (v.q.size() != std::size_t(2 * kQ)) {
        info.bad = "singular curve vertices need q and the kernel vector v (36 numbers)";
        return info;
      }
      double s = 0.0;
      for (int k = 0; k < kQ; ++k) s += v.q[kQ + k] * v.q[kQ + k];
      if (!(s > 0.0)) {
        info.bad = "kernel vector v is zero";
        return info;
      }
      for (int k = 0; k < kQ; ++k) info.sing.c[k] = v.q[kQ + k] / s;
      return info;
    }
    const int lead = int(a.leading.size());
    const bool stationary = n > 6 && lead >= 1 && lead < kLead && (lead == 1 || lead == kK2);
    if (lead != kLead && !stationary) {
      info.bad = "arc has " + std::to_string(a.leading.size()) + " leading constraints (" + std::to_string(n) +
                 " cables: " + std::to_string(kLead) + ", or fewer for a stationary piece)";
      return info;
    }
    if (stationary) info.stationary = lead;
    for (int j = 0; j < lead; ++j) {
      const auto lim = ctx.limit_of(a.leading[j]);
      if (!lim) {
        info.bad = "leading constraint " + workspace::to_string(a.leading[j].kind) + " " + std::to_string(a.leading[j].cable) +
                   " is not a constraint of this slice";
        return info;
      }
      for (const Limit& l : info.limits)
        if (same_limit(l, *lim)) {
          info.bad = "repeated leading constraint";
          return info;
        }
      info.limits.push_back(*lim);
      if (!stationary) info.arc.limits[j] = *lim;
    }
    if (stationary) {
      info.st1.model = info.st2.model = &ctx.model;
      info.st1.z = info.st2.z = ctx.z;
      info.st1.scale = info.st2.scale = rep.slice.T;
      for (int j = 0; j < lead; ++j) {
        const double sg = -ctx.inside_sign(info.limits[j]);  // v_j = sg * residual <= 0 inside
        if (lead == 1) {
          info.st1.limits[0] = info.limits[0];
          info.st1.sign[0] = sg;
        } else {
          info.st2.limits[j] = info.limits[j];
          info.st2.sign[j] = sg;
        }
      }
    }
    return info;
  }

  // The end-point that an arc's end vertex is, if any: same place, and its n - 4 constraints
  // hold the arc's n - 5.
  const workspace::EndPoint* end_point_at(const workspace::Arc& a, std::size_t k) const {
    if (k != 0 && k + 1 != a.vertices.size()) return nullptr;
    const workspace::Vertex& v = a.vertices[k];
    for (const workspace::EndPoint& e : rep.end_points) {
      if (!(std::hypot(e.x - v.x, e.y - v.y) <= 1e-9 * (1.0 + std::fabs(v.x) + std::fabs(v.y))) ||
          e.leading.size() != std::size_t(kLead + 1))
        continue;
      bool holds = true;
      for (const auto& l : a.leading) {
        bool found = false;
        for (const auto& m : e.leading) found = found || (m.kind == l.kind && m.cable == l.cable);
        holds = holds && found;
      }
      if (holds) return &e;
    }
    return nullptr;
  }

  // The end-point's constraint that is not one of the arc's.
  std::optional<Limit> other_limit(const workspace::EndPoint& e, const std::vector<Limit>& mine) const {
    for (const auto& l : e.leading) {
      const auto lim = ctx.limit_of(l);
      if (!lim) continue;
      bool in = false;
      for (const Limit& m : mine) in = in || same_limit(*lim, m);
      if (!in) return lim;
    }
    return std::nullopt;
  }

  template <std::size_t K>
  static std::array<Limit, K> to_array(const std::vector<Limit>& v) {
    std::array<Limit, K> a{};
    for (std::size_t j = 0; j < K && j < v.size(); ++j) a[j] = v[j];
    return a;
  }

  // ---- point items ------------------------------------------------------------------------
  ItemResult vertex(std::size_t ai, std::size_t k) {
    const workspace::Arc& a = rep.arcs[ai];
    const workspace::Vertex& v = a.vertices[k];
    const ArcInfo& info = arcs[ai];
    ItemResult it = make_item(ItemKind::vertex, a.id, int(k));
    it.x = v.x;
    it.y = v.y;
    VertexState& st = vstate[ai][k];
    if (!info.bad.empty()) {
      it.reason = "no unique solution: " + info.bad;
      return it;
    }
    if constexpr (n == 6) if (info.singular) {
      std::array<double, SingularFamily::N> w;
      if (v.q.size() != std::size_t(2 * kQ)) {
        it.reason = "no unique solution: vertex lacks the kernel vector";
        return it;
      }
      std::copy(v.q.begin(), v.q.end(), w.begin());
      w[SingularFamily::X] = v.x;
      w[SingularFamily::Y] = v.y;
      if (!finite_all(w)) {
        it.reason = "no unique solution: non-finite reported value";
        return it;
      }
      // A fold end (the curve's end vertex at a listed end-point with a constraint at its bound):
      // the fold-end system, with the curve's normalisation, and that constraint as an equation.
      if (const workspace::EndPoint* e = end_point_at(a, k))
        if (const auto lim = other_limit(*e, {})) {
          const auto pb = certify_point<I, SingularFamily::N>(ctx, fold_end_system(*lim, info.sing.c), w, -1, kQ);
          finish_point(it, pb, {*lim}, st, w);
          return it;
        }
      const bool fix_x = tangent_along_x(info.sing, w);
      Eigen::Vector3d C(v.x, v.y, ctx.z);
      const SingularSystem<n> sys(ctx.model, C, fix_x ? 1 : 0, info.sing.c);
      const auto pb = certify_point<I, SingularFamily::N>(ctx, sys, w, fix_x ? SingularFamily::X : SingularFamily::Y, kQ);
      finish_point(it, pb, {}, st, w);
      return it;
    }
    if constexpr (n > 6)
      if (info.stationary) {
        const bool end = k == 0 || k + 1 == a.vertices.size();
        if (info.stationary == 1) {
          stationary_vertex(info.st1, v, it, st, info.limits);
          if (!it.certified && end) stationary_event(info.st1, v, it, st, info.limits);
        } else {
          stationary_vertex(info.st2, v, it, st, info.limits);
          if (!it.certified && end) stationary_event(info.st2, v, it, st, info.limits);
        }
        return it;
      }
    std::array<double, ArcFam::N> w;
    if (v.q.size() < std::size_t(kQ)) {
      it.reason = "no unique solution: vertex has fewer than " + std::to_string(kQ) + " IK unknowns";
      return it;
    }
    std::copy(v.q.begin(), v.q.begin() + kQ, w.begin());
    w[ArcFam::X] = v.x;
    w[ArcFam::Y] = v.y;
    if (!finite_all(w)) {
      it.reason = "no unique solution: non-finite reported value";
      return it;
    }
    if (const workspace::EndPoint* e = end_point_at(a, k)) {
      const auto other = other_limit(*e, info.limits);
      if (other) {
        std::vector<Limit> all = info.limits;
        all.push_back(*other);
        const BorderSystem<n, kLead + 1> sys(ctx.model, to_array<kLead + 1>(all), Eigen::Vector3d(0, 0, ctx.z));
        const auto pb = certify_point<I, ArcFam::N>(ctx, sys, w, -1, kQ);
        finish_point(it, pb, all, st, w);
        return it;
      }
    }
    const bool fix_x = tangent_along_x(info.arc, w);
    const BorderSystem<n, kLead> sys(ctx.model, info.arc.limits, Eigen::Vector3d(v.x, v.y, ctx.z), fix_x ? 1 : 0);
    const auto pb = certify_point<I, ArcFam::N>(ctx, sys, w, fix_x ? ArcFam::X : ArcFam::Y, kQ);
    finish_point(it, pb, info.limits, st, w);
    return it;
  }

  // A vertex of a stationary piece: q = (q[3n], mu[2n + 6], lambda[k - 1]) as reported, the
  // family KktFamily<n, k> with the pose coordinate along which the tangent is larger fixed.
  template <class Fam>
  void stationary_vertex(const Fam& fam, const workspace::Vertex& v, ItemResult& it, VertexState& st,
                         const std::vector<Limit>& lim) {
    constexpr int NU = Fam::N;
    if (v.q.size() != std::size_t(NU - 2)) {
      it.reason = "no unique solution: a vertex of a stationary piece needs q, mu and lambda (" +
                  std::to_string(NU - 2) + " numbers, not " + std::to_string(v.q.size()) + ")";
      return;
    }
    std::array<double, NU> w;
    std::copy(v.q.begin(), v.q.begin() + Fam::Q, w.begin());
    w[Fam::X] = v.x;
    w[Fam::Y] = v.y;
    std::copy(v.q.begin() + Fam::Q, v.q.end(), w.begin() + Fam::MU);
    if (!finite_all(w)) {
      it.reason = "no unique solution: non-finite reported value";
      return;
    }
    const bool fix_x = tangent_along_x(fam, w);
    const int P = fix_x ? Fam::X : Fam::Y;
    const FixedParameter<Fam> sys{&fam, P, w[P]};
    auto pb = certify_point<I, NU>(ctx, sys, w, P, kQ);
    if (pb.certified) {  // certify_point takes the last two unknowns for the pose
      pb.radius = 0.0;
      for (int j : {Fam::X, Fam::Y})
        pb.radius = std::max(pb.radius, static_cast<double>(mag(pb.box[j] - I(w[j]))));
    }
    finish_point(it, pb, lim, st, w);
  }

  // A stationary piece's end vertex that the plain test refuses: where the piece meets an arc or a
  // piece with one more constraint at its bound (another cable at T: the side condition H_j < T^2
  // cannot hold strictly there), or one with one cable less (a multiplier reaches 0). The vertex
  // is then a zero of KktEvent<n, k> (that constraint, or lambda_j = 0, as the last equation; x
  // and y free: square), the other side conditions strict. Floating point only picks the
  // candidate equations (a constraint or a multiplier within 1e-6 of zero at the reported
  // point); the interval test is the proof.
  template <class Fam>
  void stationary_event(const Fam& fam, const workspace::Vertex& v, ItemResult& it, VertexState& st,
                        const std::vector<Limit>& lim) {
    constexpr int NU = Fam::N, kk = Fam::L + 1;
    if (v.q.size() != std::size_t(NU - 2)) return;
    std::array<double, NU> w;
    std::copy(v.q.begin(), v.q.begin() + Fam::Q, w.begin());
    w[Fam::X] = v.x;
    w[Fam::Y] = v.y;
    std::copy(v.q.begin() + Fam::Q, v.q.end(), w.begin() + Fam::MU);
    if (!finite_all(w)) return;
    struct Candidate {
      double r;
      std::optional<Limit> extra;  // or a multiplier
      int zero;
    };
    std::vector<Candidate> cands;
    for (const SliceConstraint& sc : ctx.constraints) {
      bool mine = false;
      for (const Limit& l : lim) mine = mine || same_limit(l, sc.lim);
      const double r = std::fabs(ctx.model.limit_residual(sc.lim, w.data()));
      if (!mine && r <= 1e-6) cands.push_back({r, sc.lim, -1});
    }
    const auto lam = kkt_lambdas_of<n, kk>(w.data() + Fam::LAM);
    for (int j = 0; j < kk; ++j)
      if (std::fabs(lam[j]) <= 1e-6) cands.push_back({std::fabs(lam[j]), std::nullopt, j});
    std::sort(cands.begin(), cands.end(), [](const Candidate& a, const Candidate& b) { return a.r < b.r; });
    const std::string plain = it.reason;
    for (const Candidate& c : cands) {
      KktEvent<n, kk> ev;
      ev.fam = fam;
      ev.zero = c.zero;
      if (c.extra) {
        ev.extra = *c.extra;
        ev.sign_extra = -ctx.inside_sign(*c.extra);
      }
      auto pb = certify_point<I, NU>(ctx, ev, w, -1, kQ);
      if (pb.certified) {
        pb.radius = 0.0;
        for (int j : {Fam::X, Fam::Y})
          pb.radius = std::max(pb.radius, static_cast<double>(mag(pb.box[j] - I(w[j]))));
      }
      std::vector<Limit> skip = lim;
      if (c.extra) skip.push_back(*c.extra);
      ItemResult trial = it;
      trial.reason.clear();
      VertexState ts;
      finish_point(trial, pb, skip, ts, w);
      if (!trial.certified) continue;
      trial.note = "event vertex on KktEvent<" + std::to_string(n) + ", " + std::to_string(kk) + ">, x and y free: " +
                   (c.extra ? ctx.name_of(*c.extra) + " at its bound" : "lambda_" + std::to_string(c.zero + 1) + " = 0") +
                   (trial.note.empty() ? "" : "; " + trial.note);
      ts.event = c.extra;
      it = trial;
      st = ts;
      return;
    }
    it.reason = plain + (cands.empty() ? "" : " (and not proven as an event vertex either)");
  }

  // A point proven only in a box larger than the tolerance asked for says so.
  void note_tolerance(ItemResult& it) const {
    if (!(it.tolerance > ctx.opt.tolerance)) return;
    char b[96];
    std::snprintf(b, sizeof b, "proven at box radius %g (relative), not at %g", it.tolerance, ctx.opt.tolerance);
    it.note += (it.note.empty() ? "" : "; ") + std::string(b);
  }

  template <int NU, std::size_t NW>
  void finish_point(ItemResult& it, const PointBox<I, NU>& pb, const std::vector<Limit>& skip, VertexState& st,
                    const std::array<double, NW>& w) {
    it.radius = pb.radius;
    it.radius_q = pb.radius_q;
    it.tolerance = pb.tolerance;
    if (!pb.certified) {
      it.reason = pb.reason;
      return;
    }
    note_tolerance(it);
    const std::string side = side_conditions<I>(ctx, pb.box.data(), skip);
    if (!side.empty()) {
      it.reason = side;
      return;
    }
    it.certified = true;
    st.certified = true;
    st.radius = pb.radius;
    st.box.assign(pb.box.begin(), pb.box.end());
    st.w.assign(w.begin(), w.end());
  }

  ItemResult end_point(const workspace::EndPoint& e) {
    ItemResult it = make_item(ItemKind::end_point, -1, e.id);
    it.x = e.x;
    it.y = e.y;
    std::vector<Limit> lim;
    int singular = 0;
    for (const auto& l : e.leading) {
      if (auto L = ctx.limit_of(l)) lim.push_back(*L);
      singular += l.kind == workspace::ConstraintKind::singular;
    }
    if (singular > 0) return fold_end(e, lim, singular, it);
    bool distinct = lim.size() == std::size_t(kLead + 1);
    for (std::size_t a = 0; a < lim.size(); ++a)
      for (std::size_t b = 0; b < a; ++b) distinct = distinct && !same_limit(lim[a], lim[b]);
    if (!distinct) {
      it.reason = "no unique solution: an end-point needs " + std::to_string(kLead + 1) +
                  " different constraints of this slice";
      return it;
    }
    if (e.q.size() < std::size_t(kQ)) {
      it.reason = "no unique solution: fewer than " + std::to_string(kQ) + " IK unknowns";
      return it;
    }
    std::array<double, ArcFam::N> w;
    std::copy(e.q.begin(), e.q.begin() + kQ, w.begin());
    w[ArcFam::X] = e.x;
    w[ArcFam::Y] = e.y;
    if (!finite_all(w)) {
      it.reason = "no unique solution: non-finite reported value";
      return it;
    }
    const BorderSystem<n, kLead + 1> sys(ctx.model, to_array<kLead + 1>(lim), Eigen::Vector3d(0, 0, ctx.z));
    const auto pb = certify_point<I, ArcFam::N>(ctx, sys, w, -1, kQ);
    VertexState st;
    finish_point(it, pb, lim, st, w);
    return it;
  }

  // A singular curve's end on a constraint's bound, x and y free: IK, J_q v = 0, c . v = 1 and
  // the constraint at its bound (FoldEndSystem, 38 x 38), c = v / |v|^2 of the reported v.
  FoldEndSystem<n> fold_end_system(const Limit& lim, const std::array<double, kQ>& c) const {
    FoldEndSystem<n> sys;
    sys.model = &ctx.model;
    sys.lim = lim;
    sys.z = ctx.z;
    sys.c = c;
    return sys;
  }

  ItemResult fold_end(const workspace::EndPoint& e, const std::vector<Limit>& lim, int singular, ItemResult& it) {
    if constexpr (n != 6) {
      it.reason = "singular: fold ends of robots with more than 6 cables are not verified";
      return it;
    } else {
      if (singular != 1 || lim.size() != 1 || e.leading.size() != 2) {
        it.reason = "no unique solution: a fold end needs the singular curve and one constraint of this slice";
        return it;
      }
      if (e.q.size() != std::size_t(2 * kQ)) {
        it.reason = "no unique solution: a fold end needs q and the kernel vector v (36 numbers)";
        return it;
      }
      std::array<double, SingularFamily::N> w;
      std::copy(e.q.begin(), e.q.end(), w.begin());
      w[SingularFamily::X] = e.x;
      w[SingularFamily::Y] = e.y;
      if (!finite_all(w)) {
        it.reason = "no unique solution: non-finite reported value";
        return it;
      }
      double s2 = 0.0;
      for (int k = 0; k < kQ; ++k) s2 += w[kQ + k] * w[kQ + k];
      if (!(s2 > 0.0)) {
        it.reason = "singular: the kernel vector is zero";
        return it;
      }
      std::array<double, kQ> c;
      for (int k = 0; k < kQ; ++k) c[k] = w[kQ + k] / s2;
      const auto pb = certify_point<I, SingularFamily::N>(ctx, fold_end_system(lim[0], c), w, -1, kQ);
      VertexState st;
      finish_point(it, pb, lim, st, w);
      return it;
    }
  }

  ItemResult crossing(const workspace::Crossing& c) {
    ItemResult it = make_item(ItemKind::crossing, -1, c.id);
    it.x = c.x;
    it.y = c.y;
    const workspace::Arc* A[2] = {nullptr, nullptr};
    for (int s = 0; s < 2 && s < int(c.arcs.size()); ++s)
      for (const auto& a : rep.arcs)
        if (a.id == c.arcs[s]) A[s] = &a;
    if (!A[0] || !A[1] || A[0]->leading.size() != std::size_t(kLead) || A[1]->leading.size() != std::size_t(kLead)) {
      it.reason = "no unique solution: the crossing's arcs are missing";
      return it;
    }
    std::vector<Limit> la, lb;
    for (int j = 0; j < kLead; ++j) {
      const auto a = ctx.limit_of(A[0]->leading[j]), b = ctx.limit_of(A[1]->leading[j]);
      if (!a || !b) {
        it.reason = "no unique solution: an arc of the crossing has no constraint of this slice";
        return it;
      }
      la.push_back(*a);
      lb.push_back(*b);
    }
    if (c.q.size() != 2 || c.q[0].size() < std::size_t(kQ) || c.q[1].size() < std::size_t(kQ)) {
      it.reason = "no unique solution: the crossing needs the IK solution of both arcs";
      return it;
    }
    std::array<double, CrossSys::N> w;
    std::copy(c.q[0].begin(), c.q[0].begin() + kQ, w.begin());
    std::copy(c.q[1].begin(), c.q[1].begin() + kQ, w.begin() + kQ);
    w[CrossSys::X] = c.x;
    w[CrossSys::Y] = c.y;
    if (!finite_all(w)) {
      it.reason = "no unique solution: non-finite reported value";
      return it;
    }
    const CrossSys sys{&ctx.model, to_array<kLead>(la), to_array<kLead>(lb), ctx.z};
    const auto pb = certify_point<I, CrossSys::N>(ctx, sys, w, -1, 2 * kQ);
    it.radius = pb.radius;
    it.radius_q = pb.radius_q;
    it.tolerance = pb.tolerance;
    if (!pb.certified) {
      it.reason = pb.reason;
      return it;
    }
    note_tolerance(it);
    for (int s = 0; s < 2; ++s) {
      const std::string side = side_conditions<I>(ctx, pb.box.data() + s * kQ, s == 0 ? la : lb);
      if (!side.empty()) {
        it.reason = side + " (solution of arc " + std::to_string(c.arcs[s]) + ")";
        return it;
      }
    }
    bool apart = false;
    for (int k = 0; k < kQ; ++k) apart = apart || intersect(pb.box[k], pb.box[kQ + k]).is_empty();
    if (!apart) {
      it.reason = "no unique solution: the two IK solutions are not proven distinct (an end-point?)";
      return it;
    }
    it.certified = true;
    return it;
  }

  ItemResult singular_point(const workspace::SingularPoint& p) {
    ItemResult it = make_item(ItemKind::singular_point, -1, p.id);
    it.x = p.x;
    it.y = p.y;
    if constexpr (n != 6) {
      it.reason = "singular: singular points of robots with more than 6 cables are not verified";
      return it;
    } else {
    if (!p.on_curve || p.q.size() != std::size_t(2 * kQ)) {
      it.reason = "singular: the report gives no point of the singular curve (not solved on IK + J v = 0)";
      return it;
    }
    SingularFamily fam;
    fam.model = &ctx.model;
    fam.z = ctx.z;
    double s = 0.0;
    for (int k = 0; k < kQ; ++k) s += p.q[kQ + k] * p.q[kQ + k];
    if (!(s > 0.0)) {
      it.reason = "singular: the kernel vector is zero";
      return it;
    }
    for (int k = 0; k < kQ; ++k) fam.c[k] = p.q[kQ + k] / s;
    std::array<double, SingularFamily::N> w;
    std::copy(p.q.begin(), p.q.end(), w.begin());
    w[SingularFamily::X] = p.x;
    w[SingularFamily::Y] = p.y;
    if (!finite_all(w)) {
      it.reason = "no unique solution: non-finite reported value";
      return it;
    }
    const bool fix_x = tangent_along_x(fam, w);
    const SingularSystem<n> sys(ctx.model, Eigen::Vector3d(p.x, p.y, ctx.z), fix_x ? 1 : 0, fam.c);
    const auto pb = certify_point<I, SingularFamily::N>(ctx, sys, w, fix_x ? SingularFamily::X : SingularFamily::Y, kQ);
    VertexState st;
    finish_point(it, pb, {}, st, w);
    return it;
    }
  }

  // ---- arc pieces -----------------------------------------------------------------------
  template <class Fam>
  std::optional<std::array<double, Fam::N>> solve_at(const Fam& fam, int P, double s, std::array<double, Fam::N> w) {
    const FixedParameter<Fam> sys{&fam, P, s};
    std::array<double, Fam::M> u = drop<Fam::N>(w, P);
    NewtonOptions no;
    no.max_iterations = 20;
    no.damped = true;
    const NewtonResult nr = newton(sys, u, no);
    if (!nr.converged) return std::nullopt;
    return sys.full(u);
  }

  template <class Fam>
  bool tubes(const Fam& fam, int P, const std::array<double, Fam::N>& w0, const std::array<double, Fam::N>& w1,
             int depth, std::vector<Tube<I, Fam::N>>& out) {
    auto t = tube_test<I>(fam, P, w0, w1);
    if (t.outcome == Outcome::certified) {
      out.push_back(std::move(t));
      return true;
    }
    if (depth >= ctx.opt.max_bisections) return false;
    const double sm = 0.5 * (w0[P] + w1[P]);
    std::array<double, Fam::N> guess;
    for (int k = 0; k < Fam::N; ++k) guess[k] = 0.5 * (w0[k] + w1[k]);
    const auto wm = solve_at(fam, P, sm, guess);
    if (!wm) return false;
    return tubes(fam, P, w0, *wm, depth + 1, out) && tubes(fam, P, *wm, w1, depth + 1, out);
  }

  // Consecutive tubes a (ending at s) and b (starting at s) follow one curve: the zero of F(., s)
  // that each encloses at s is the same. So when one enclosure lies in the other tube's
  // uniqueness region, or else when F(., s) has exactly one zero in a box holding both
  // enclosures (Krawczyk at s). The second is needed when the tubes' radii differ: each
  // enclosure can overhang the other's region in a different component.
  template <class Fam>
  bool linked(const Fam& fam, const Tube<I, Fam::N>& a, const Tube<I, Fam::N>& b, double s) const {
    constexpr int NU = Fam::N;
    const Box<I, NU> ea = a.at(s), eb = b.at(s);
    if (b.holds(ea) || a.holds(eb)) return true;
    const FixedParameter<Fam> sys{&fam, a.P, s};
    std::array<double, NU - 1> c, R;
    for (int k = 0, j = 0; k < NU; ++k) {
      if (k == a.P) continue;
      const double lo = std::min(lo_of(ea[k]), lo_of(eb[k])), hi = std::max(hi_of(ea[k]), hi_of(eb[k]));
      c[j] = 0.5 * (lo + hi);
      // X = c + [-R, R] must hold [lo, hi]: R above both half-widths, with a margin.
      R[j] = rounding::mul_up(1.0 + 1e-6, std::max(rounding::sub_up(hi, c[j]), rounding::sub_up(c[j], lo)));
      ++j;
    }
    const auto pr = point_test<I>(sys, c, R, ctx.method);
    return pr.outcome == Outcome::certified;
  }

  // What a certified piece leaves for the border pass: its parameter, its range and its tubes.
  template <int NU>
  struct PieceTubes {
    int P = 0;
    double lo = 0.0, hi = 0.0;  // the piece's parameter range (between its vertices)
    std::array<double, NU> w0{}, w1{};  // curve points at the ends of the first and last tube
    std::vector<Tube<I, NU>> tubes;
  };

  template <class Fam>
  ItemResult piece_of(const Fam& fam, std::size_t ai, std::size_t k, const std::vector<Limit>& leading,
                      PieceTubes<Fam::N>* keep = nullptr) {
    constexpr int NU = Fam::N;
    const workspace::Arc& a = rep.arcs[ai];
    ItemResult it = make_item(ItemKind::piece, a.id, int(k));
    const VertexState& A = vstate[ai][k];
    const VertexState& B = vstate[ai][k + 1];
    it.x = 0.5 * (a.vertices[k].x + a.vertices[k + 1].x);
    it.y = 0.5 * (a.vertices[k].y + a.vertices[k + 1].y);
    if (!A.certified || !B.certified) {
      it.reason = "link: vertex " + std::to_string(A.certified ? k + 1 : k) + " of the arc is not certified";
      return it;
    }
    std::array<double, NU> wa, wb;
    Box<I, NU> ba, bb;
    for (int j = 0; j < NU; ++j) {
      wa[j] = A.w[j];
      wb[j] = B.w[j];
      ba[j] = A.box[j];
      bb[j] = B.box[j];
    }
    const double vr = std::max(A.radius, B.radius);
    const double dx = wb[Fam::X] - wa[Fam::X], dy = wb[Fam::Y] - wa[Fam::Y];
    if (std::fabs(dx) < 1e-14 && std::fabs(dy) < 1e-14) {  // a repeated vertex (closed loops)
      it.certified = true;
      it.hausdorff = rounding::add_up(vr, 0.0);
      return it;
    }
    const int P = std::fabs(dx) >= std::fabs(dy) ? Fam::X : Fam::Y;
    const int Tc = P == Fam::X ? Fam::Y : Fam::X;
    const bool a_first = wa[P] < wb[P];
    const std::array<double, NU>& wl = a_first ? wa : wb;
    const std::array<double, NU>& wh = a_first ? wb : wa;
    const double delta = 2.0 * std::max(static_cast<double>(rad(ba[P])), static_cast<double>(rad(bb[P]))) +
                         1e-12 * (1.0 + std::fabs(wl[P]) + std::fabs(wh[P]));
    const auto w0 = solve_at(fam, P, wl[P] - delta, wl);
    const auto w1 = solve_at(fam, P, wh[P] + delta, wh);
    if (!w0 || !w1) {
      it.reason = "no unique solution: Newton found no curve point at the piece's ends";
      return it;
    }
    std::vector<Tube<I, NU>> ts;
    if (!tubes(fam, P, *w0, *w1, 0, ts)) {
      it.reason = "no unique solution: no tube encloses the piece after " + std::to_string(ctx.opt.max_bisections) +
                  " bisections";
      return it;
    }
    // Side conditions over each tube; at an end that is an end-point, its other constraint is
    // proven below its bound by monotonicity (zero at the end-point, strictly monotone). A tube
    // where they stay undecided is split, up to 32 extra tubes.
    const workspace::EndPoint* el = end_point_at(a, a_first ? k : k + 1);
    const workspace::EndPoint* eh = end_point_at(a, a_first ? k + 1 : k);
    // (On a singular curve the end-point is a fold end: its one constraint.)
    // (At a stationary piece's event vertex: the event's constraint.)
    const std::optional<Limit> lim_l = el ? other_limit(*el, leading) : (a_first ? A : B).event;
    const std::optional<Limit> lim_h = eh ? other_limit(*eh, leading) : (a_first ? B : A).event;
    int splits = 0;
    for (std::size_t i = 0; i < ts.size();) {
      const Tube<I, NU>& t = ts[i];
      auto monotone = [&](const Limit& c) {
        const bool at_l = i == 0 && lim_l && same_limit(*lim_l, c);
        const bool at_h = i + 1 == ts.size() && lim_h && same_limit(*lim_h, c);
        if (!at_l && !at_h) return false;
        using D1 = Dual<I, 1>;
        std::array<D1, kQ> qd;
        for (int j = 0; j < kQ; ++j) {
          qd[j] = D1(t.hull[j]);
          qd[j].v[0] = t.derivative[j];
        }
        const I d = ctx.model.limit_residual(c, qd.data()).v[0] * I(ctx.inside_sign(c));  // d margin / d s
        // margin = 0 at the end-point, > 0 inside: decreasing towards the high end, increasing
        // away from the low end.
        return at_h ? hi_of(d) < 0.0 : lo_of(d) > 0.0;
      };
      const std::string side = side_conditions<I>(ctx, t.hull.data(), leading, monotone);
      if (side.empty()) {
        ++i;
        continue;
      }
      std::vector<Tube<I, NU>> halves;
      const bool undecided = side.find("undecided") != std::string::npos;
      if (undecided && splits < 32) {
        std::array<double, NU> w0 = t.w0, w1 = t.w0;
        for (int j = 0; j < NU; ++j) w1[j] = t.w0[j] + t.g[j] * (t.s1 - t.s0);
        w1[P] = t.s1;
        // The tube's own end points are curve points up to rounding: re-solve them.
        const auto a0 = solve_at(fam, P, t.s0, w0), a1 = solve_at(fam, P, t.s1, w1);
        if (a0 && a1) {
          std::array<double, NU> mid;
          for (int j = 0; j < NU; ++j) mid[j] = 0.5 * ((*a0)[j] + (*a1)[j]);
          const auto am = solve_at(fam, P, 0.5 * (t.s0 + t.s1), mid);
          if (am) {
            auto h0 = tube_test<I>(fam, P, *a0, *am), h1 = tube_test<I>(fam, P, *am, *a1);
            if (h0.outcome == Outcome::certified && h1.outcome == Outcome::certified) {
              halves.push_back(std::move(h0));
              halves.push_back(std::move(h1));
            }
          }
        }
      }
      if (halves.empty()) {
        it.reason = side + " (tube " + std::to_string(i) + " of " + std::to_string(ts.size()) + ")";
        return it;
      }
      ++splits;
      ts[i] = std::move(halves[0]);
      ts.insert(ts.begin() + long(i) + 1, std::move(halves[1]));
    }
    it.boxes = int(ts.size());
    // Links: consecutive tubes share their end and its curve point (linked); both vertices lie in
    // the first / last tube.
    for (std::size_t i = 0; i + 1 < ts.size(); ++i) {
      const double s = ts[i].s1;
      if (!linked(fam, ts[i], ts[i + 1], s)) {
        it.reason = "link: consecutive tubes of the piece are not proven to hold one curve point";
        return it;
      }
    }
    const Box<I, NU>& bl = a_first ? ba : bb;
    const Box<I, NU>& bh = a_first ? bb : ba;
    if (!ts.front().holds(bl) || !ts.back().holds(bh)) {
      it.reason = "link: a vertex's box does not lie in the piece's tube (change of branch?)";
      return it;
    }
    // Hausdorff: the segment and the curve are graphs over the parameter on [s_a, s_b]; their
    // distance is at most the largest |t(s) - chord(s)|, linear in s but for the tube's radius.
    const double sa = wa[P], sb = wb[P];
    const I ta(wa[Tc]), tb(wb[Tc]);
    const I slope = (tb - ta) / (I(sb) - I(sa));
    double h = 0.0;
    const double lo = std::min(sa, sb), hi = std::max(sa, sb);
    for (const auto& t : ts) {
      const double s0 = std::max(t.s0, lo), s1 = std::min(t.s1, hi);
      if (s0 > s1) continue;
      for (double s : {s0, s1}) {
        const I chord = ta + slope * (I(s) - I(sa));
        const I dev = t.centre(I(s))[Tc] - chord;
        h = std::max(h, rounding::add_up(static_cast<double>(mag(dev)), t.b[Tc]));
      }
    }
    it.hausdorff = rounding::add_up(h, vr);
    it.radius = vr;
    if (ctx.opt.max_hausdorff > 0.0 && !(it.hausdorff <= ctx.opt.max_hausdorff)) {
      it.reason = "hausdorff: bound " + std::to_string(it.hausdorff) + " m exceeds the limit";
      return it;
    }
    it.certified = true;
    if (keep) {
      keep->P = P;
      keep->lo = lo;
      keep->hi = hi;
      keep->w0 = *w0;
      keep->w1 = *w1;
      keep->tubes = std::move(ts);
    }
    return it;
  }

  // One piece of arc ai, between its vertices k and k + 1 (run_piece.hxx).
  ItemResult piece(std::size_t ai, std::size_t k);

  // ---- the multipliers along an arc (n > 6) ------------------------------------------------
  // The stationarity of min over the IK variety of max_j v_j, v_j = -inside_j * limit residual_j
  // (<= 0 inside), as KktFamily<n, n - 5> writes it (robots/kkt_systems.hpp), multipliers lambda
  // (sum 1) and mu. On an arc of n - 5 constraints it is linear in (mu, lambda) given (q, X), so
  // its solution over each arc tube's enclosure encloses lambda along the arc's own curve
  // (arc_signs, multipliers.hpp). On a stationary piece (k < n - 5) lambda is among the unknowns
  // of the piece's own family KktFamily<n, k>, whose tubes enclose it (add_signs).
  static constexpr int kK = n - 5;
  using KktFam = KktFamily<n, (n > 6 ? n - 5 : 1)>;
  static constexpr int kNK = KktFam::N;

  struct TubeSigns {
    int count = 0;  // multipliers (active constraints)
    double s0 = 0.0, s1 = 0.0, length = 0.0;  // parameter range within the piece; chord length [m]
    std::array<double, kK> lo{}, hi{};        // lambda_j over the tube
    std::array<double, kK> dlo{}, dhi{};      // d lambda_j / d s over the tube
    std::array<double, kK> end_lo{}, end_hi{}, start_lo{}, start_hi{};  // lambda_j at s1, s0
  };
  struct PieceSigns {
    bool done = false;
    std::string reason;
    std::vector<TubeSigns> tubes;  // in increasing parameter
    int P = 0;
  };
  std::vector<std::vector<PieceSigns>> psigns;

  bool needs_border(std::size_t ai) const {
    if constexpr (n == 6) return false;
    if (arcs[ai].stationary) return arcs[ai].bad.empty();
    using workspace::BorderRole;
    const BorderRole b = rep.arcs[ai].border;
    return arcs[ai].bad.empty() && (b == BorderRole::outer || b == BorderRole::interior || b == BorderRole::mixed);
  }

  KktFam kkt_family(const ArcInfo& info) const {
    KktFam f;
    f.model = &ctx.model;
    f.z = ctx.z;
    f.scale = rep.slice.T;
    for (int j = 0; j < kK; ++j) {
      f.limits[j] = info.limits[j];
      f.sign[j] = -ctx.inside_sign(info.limits[j]);
    }
    return f;
  }

  // A piece of a stationary piece: the family's own tubes enclose lambda.
  template <int kk>
  ItemResult stationary_piece(const KktFamily<n, kk>& fam, std::size_t ai, std::size_t k) {
    PieceTubes<KktFamily<n, kk>::N> keep;
    ItemResult it = piece_of(fam, ai, k, arcs[ai].limits, &keep);
    PieceSigns ps;
    ps.P = keep.P;
    if (it.certified)
      add_signs<kk>(ps, keep.tubes, keep.lo, keep.hi, keep.P);
    else
      ps.reason = "piece " + std::to_string(k) + " is not certified";
    psigns[ai][k] = std::move(ps);
    return it;
  }

  // Per tube within [lo, hi]: lambda_j over the tube and at its ends, d lambda_j / ds.
  template <int kk, int NU>
  static void add_signs(PieceSigns& ps, const std::vector<Tube<I, NU>>& kt, double lo, double hi, int P) {
    using F = KktFamily<n, kk>;
    static_assert(F::N == NU);
    const int Tc = P == F::X ? F::Y : F::X;
    for (const auto& t : kt) {
      TubeSigns ts;
      ts.count = kk;
      ts.s0 = std::max(t.s0, lo);
      ts.s1 = std::min(t.s1, hi);
      if (!(ts.s0 < ts.s1)) continue;  // beyond the piece's vertices (covered by the next piece)
      ts.length = (ts.s1 - ts.s0) * std::sqrt(1.0 + t.g[Tc] * t.g[Tc]);
      const auto lam = kkt_lambdas<n, kk>(t.hull);
      const auto la = kkt_lambdas<n, kk>(t.at(ts.s0)), lb = kkt_lambdas<n, kk>(t.at(ts.s1));
      I dsum(0.0);
      for (int j = 1; j < kk; ++j) dsum = dsum + t.derivative[F::LAM + j - 1];
      for (int j = 0; j < kk; ++j) {
        const I d = j == 0 ? -dsum : t.derivative[F::LAM + j - 1];
        ts.lo[j] = lo_of(lam[j]);
        ts.hi[j] = hi_of(lam[j]);
        ts.dlo[j] = lo_of(d);
        ts.dhi[j] = hi_of(d);
        ts.start_lo[j] = lo_of(la[j]);
        ts.start_hi[j] = hi_of(la[j]);
        ts.end_lo[j] = lo_of(lb[j]);
        ts.end_hi[j] = hi_of(lb[j]);
      }
      ps.tubes.push_back(ts);
    }
    ps.done = true;
  }

  // Per piece of an arc of n - 5 constraints: lambda over each tube's part within the piece, from
  // the linear stationarity system over the tube's enclosure (multipliers.hpp). A part where no
  // sign is proven (a lambda_j straddling 0, or no contraction) is halved, the tube's enclosure
  // over a sub-range being centre(S_sub) + [-b, b], up to kSignDepth times; once the solve
  // contracts, only while that pays: a half decided or its multipliers narrower by a tenth.
  // Where the tube's own radius b
  // dominates the enclosure, halving the parameter range narrows nothing, and halving on would
  // only multiply the solves (up to 2^kSignDepth parts per tube). Only the part at an end where
  // the arc splits needs d lambda / ds and lambda at its two ends (border_item): end_rates.
  static constexpr int kSignDepth = 6;
  static constexpr double kSignGain = 0.9;

  struct Part {
    double s0 = 0.0, s1 = 0.0;
    std::optional<Box<I, KktFam::Q>> m;  // (mu, lam) over the part, when the solve contracts
    bool decided = false;
    double width = std::numeric_limits<double>::infinity();  // widest lambda_j
  };

  // The tube's enclosure over the parameter range [s0, s1].
  static Box<I, ArcFam::N> part_box(const Tube<I, ArcFam::N>& t, double s0, double s1) {
    Box<I, ArcFam::N> u = t.centre(I(s0, s1));
    for (int j = 0; j < ArcFam::N; ++j)
      if (j != t.P) u[j] = u[j] + I(-t.b[j], t.b[j]);
    return u;
  }

  template <class AM>
  static Part eval_part(const AM& am, const Tube<I, ArcFam::N>& t, double s0, double s1) {
    Part p;
    p.s0 = s0;
    p.s1 = s1;
    p.m = multipliers_over(am, part_box(t, s0, s1));
    if (!p.m) return p;
    const auto lam = AM::lambdas(*p.m);
    bool pos = true, neg = false;
    p.width = 0.0;
    for (int j = 0; j < AM::k; ++j) {
      pos = pos && lo_of(lam[j]) > 0.0;
      neg = neg || hi_of(lam[j]) < 0.0;
      p.width = std::max(p.width, hi_of(lam[j]) - lo_of(lam[j]));
    }
    p.decided = pos || neg;
    return p;
  }

  PieceSigns arc_signs(std::size_t ai, std::size_t k, const PieceTubes<ArcFam::N>& pt) const {
    PieceSigns ps;
    ps.P = pt.P;
    if constexpr (n > 6) {
      const ArcInfo& info = arcs[ai];
      const ArcMultipliers<I, n> am{kkt_family(info)};
      std::vector<const Tube<I, ArcFam::N>*> owner;  // the tube of each part
      for (const auto& t : pt.tubes) {
        const double s0 = std::max(t.s0, pt.lo), s1 = std::min(t.s1, pt.hi);
        if (!(s0 < s1)) continue;  // beyond the piece's vertices (covered by the next piece)
        part_signs(am, t, eval_part(am, t, s0, s1), 0, ps);
        owner.resize(ps.tubes.size(), &t);
      }
      // The part at the arc's first vertex (piece 0) or last vertex (last piece) when the arc
      // splits there and claims the outer border.
      const workspace::Arc& a = rep.arcs[ai];
      if (a.border == workspace::BorderRole::outer && !ps.tubes.empty()) {
        const double sa = pt.P == ArcFam::X ? a.vertices[k].x : a.vertices[k].y;
        const double sb = pt.P == ArcFam::X ? a.vertices[k + 1].x : a.vertices[k + 1].y;
        const bool fwd = sa < sb;  // vertex k at the low end of the parameter
        if (k == 0 && a.stop_backward.kind == workspace::StopKind::split) {
          const std::size_t i = fwd ? 0 : ps.tubes.size() - 1;
          end_rates(am, info.arc, *owner[i], ps.tubes[i]);
        }
        if (k + 2 == a.vertices.size() && a.stop_forward.kind == workspace::StopKind::split) {
          const std::size_t i = fwd ? ps.tubes.size() - 1 : 0;
          end_rates(am, info.arc, *owner[i], ps.tubes[i]);
        }
      }
      ps.done = true;
    }
    return ps;
  }

  template <class AM>
  static std::optional<Box<I, AM::C>> multipliers_over(const AM& am, const Box<I, ArcFam::N>& u,
                                                      std::optional<IntervalLinear<I, AM::C>>* keep = nullptr) {
    const auto L = am.linear(u.data());
    IntervalLinear<I, AM::C> sol(L.A);
    auto m = sol.solve(L.b);
    if (keep) keep->emplace(std::move(sol));
    return m;
  }

  // du / ds over the box u of the arc's curve: J_u du = -F_s, solved over u (IntervalLinear), within
  // the tube's own derivative box.
  static Box<I, ArcFam::N> curve_rate(const ArcFam& fam, const Tube<I, ArcFam::N>& t, const Box<I, ArcFam::N>& u) {
    constexpr int M = ArcFam::M, NU = ArcFam::N;
    const int P = t.P;
    IMat<I, M, M> Ju;
    Box<I, M> rhs;
    parameter_split_jacobian(fam, u, P, Ju, rhs);
    for (auto& r : rhs) r = -r;
    Box<I, NU> du = t.derivative;
    if (const auto d = IntervalLinear<I, M>(Ju).solve(rhs))
      for (int k = 0, j = 0; k < NU; ++k) {
        if (k == P) continue;
        const I both = intersect(du[k], (*d)[j]);
        du[k] = both.is_empty() ? (*d)[j] : both;
        ++j;
      }
    return du;
  }

  // Halve p while it pays (above); its leaves go to ps in increasing parameter.
  template <class AM>
  static void part_signs(const AM& am, const Tube<I, ArcFam::N>& t, const Part& p, int depth, PieceSigns& ps) {
    if (!p.decided && depth < kSignDepth) {
      const double sm = 0.5 * (p.s0 + p.s1);
      if (p.s0 < sm && sm < p.s1) {
        const Part a = eval_part(am, t, p.s0, sm), b = eval_part(am, t, sm, p.s1);
        // Without a contraction over p, a smaller box may still contract: halve on.
        auto pays = [&](const Part& h) { return !p.m || h.decided || h.width < kSignGain * p.width; };
        if (pays(a) || pays(b)) {
          part_signs(am, t, a, depth + 1, ps);
          part_signs(am, t, b, depth + 1, ps);
          return;
        }
      }
    }
    const int Tc = t.P == ArcFam::X ? ArcFam::Y : ArcFam::X;
    TubeSigns ts;
    ts.count = AM::k;
    ts.s0 = p.s0;
    ts.s1 = p.s1;
    ts.length = (p.s1 - p.s0) * std::sqrt(1.0 + t.g[Tc] * t.g[Tc]);
    constexpr double inf = std::numeric_limits<double>::infinity();
    std::array<I, AM::k> lam{};
    if (p.m) lam = AM::lambdas(*p.m);
    for (int j = 0; j < AM::k; ++j) {
      ts.lo[j] = p.m ? lo_of(lam[j]) : -inf;
      ts.hi[j] = p.m ? hi_of(lam[j]) : inf;
      ts.dlo[j] = ts.start_lo[j] = ts.end_lo[j] = -inf;
      ts.dhi[j] = ts.start_hi[j] = ts.end_hi[j] = inf;
    }
    ps.tubes.push_back(ts);
  }

  // d lambda / ds over an undecided part and lambda at its two ends (a split end, border_item).
  template <class AM>
  static void end_rates(const AM& am, const ArcFam& fam, const Tube<I, ArcFam::N>& t, TubeSigns& ts) {
    constexpr int kk = AM::k;
    bool decided = true;
    for (int j = 0; j < kk; ++j) decided = decided && ts.lo[j] > 0.0;
    for (int j = 0; j < kk; ++j) decided = decided || ts.hi[j] < 0.0;
    if (decided) return;
    const Box<I, ArcFam::N> u = part_box(t, ts.s0, ts.s1);
    std::optional<IntervalLinear<I, AM::C>> sol;
    const auto m = multipliers_over(am, u, &sol);
    if (!m) return;
    // d m / ds = A^-1 (-(d rows / ds)), u' enclosed over the part.
    const Box<I, ArcFam::N> du = curve_rate(fam, t, u);
    Box<I, AM::C> w = am.rate(u.data(), du.data(), *m);
    for (auto& x : w) x = -x;
    if (const auto dm = sol->solve(w)) {
      const auto dl = AM::lambdas(*dm);
      I dsum(0.0);
      for (int j = 1; j < kk; ++j) dsum = dsum + dl[j];
      for (int j = 0; j < kk; ++j) {
        const I d = j == 0 ? -dsum : dl[j];  // lambda_1 = 1 - sum lam: its rate is -sum
        ts.dlo[j] = lo_of(d);
        ts.dhi[j] = hi_of(d);
      }
    }
    const auto a = multipliers_over(am, t.at(ts.s0)), b = multipliers_over(am, t.at(ts.s1));
    if (a && b) {
      const auto la = AM::lambdas(*a), lb = AM::lambdas(*b);
      for (int j = 0; j < kk; ++j) {
        ts.start_lo[j] = lo_of(la[j]);
        ts.start_hi[j] = hi_of(la[j]);
        ts.end_lo[j] = lo_of(lb[j]);
        ts.end_hi[j] = hi_of(lb[j]);
      }
    }
  }

  // ---- the border item (n > 6) -------------------------------------------------------------
  // The role of arc ai, proven from the multipliers along its pieces (run_border.hxx).
  ItemResult border_item(std::size_t ai) const;

  // ---- the passes -----------------------------------------------------------------------
  template <class F>
  void parallel(std::size_t count, const F& f, const char* stage) {
    std::atomic<std::size_t> done{0};
    std::atomic<bool> stop{false};
    const int threads = std::max(1, ctx.opt.threads);
#pragma omp parallel for schedule(dynamic, 4) num_threads(threads)
    for (long i = 0; i < long(count); ++i) {
      if (stop.load(std::memory_order_relaxed)) continue;
      scope();
      f(std::size_t(i));
      const std::size_t d = ++done;
      if (ctx.opt.progress && omp_get_thread_num() == 0 && (d % 500 == 0 || d == count))
        ctx.opt.progress(stage, std::to_string(d) + "/" + std::to_string(count));
      if (ctx.opt.cancelled && omp_get_thread_num() == 0 && ctx.opt.cancelled()) stop = true;
    }
    if (stop) throw workspace::Cancelled();
    if (ctx.opt.progress) ctx.opt.progress(stage, std::to_string(count) + "/" + std::to_string(count));
  }

  static ItemResult guarded(const std::function<ItemResult()>& f, ItemResult fallback) {
    try {
      return f();
    } catch (const std::exception& e) {
      fallback.reason = std::string("no unique solution: error: ") + e.what();
      return fallback;
    }
  }

  void run(std::vector<ItemResult>& out) {
    arcs.clear();
    vstate.assign(rep.arcs.size(), {});
    psigns.assign(rep.arcs.size(), {});
    for (std::size_t a = 0; a < rep.arcs.size(); ++a) {
      arcs.push_back(arc_info(rep.arcs[a]));
      vstate[a].resize(rep.arcs[a].vertices.size());
      psigns[a].resize(rep.arcs[a].vertices.empty() ? 0 : rep.arcs[a].vertices.size() - 1);
    }
    // Pass 1: vertices, end-points, crossings, singular points.
    struct Job {
      int kind;  // 0 vertex, 1 end-point, 2 crossing, 3 singular point
      std::size_t a, k;
    };
    std::vector<Job> jobs;
    for (std::size_t a = 0; a < rep.arcs.size(); ++a)
      for (std::size_t k = 0; k < rep.arcs[a].vertices.size(); ++k) jobs.push_back({0, a, k});
    for (std::size_t e = 0; e < rep.end_points.size(); ++e) jobs.push_back({1, e, 0});
    for (std::size_t c = 0; c < rep.crossings.size(); ++c) jobs.push_back({2, c, 0});
    for (std::size_t s = 0; s < rep.singular_points.size(); ++s) jobs.push_back({3, s, 0});
    std::vector<ItemResult> point(jobs.size());
    parallel(jobs.size(), [&](std::size_t i) {
      const Job& j = jobs[i];
      switch (j.kind) {
        case 0: point[i] = guarded([&] { return vertex(j.a, j.k); }, make_item(ItemKind::vertex, rep.arcs[j.a].id, int(j.k))); break;
        case 1: point[i] = guarded([&] { return end_point(rep.end_points[j.a]); }, make_item(ItemKind::end_point, -1, rep.end_points[j.a].id)); break;
        case 2: point[i] = guarded([&] { return crossing(rep.crossings[j.a]); }, make_item(ItemKind::crossing, -1, rep.crossings[j.a].id)); break;
        default: point[i] = guarded([&] { return singular_point(rep.singular_points[j.a]); }, make_item(ItemKind::singular_point, -1, rep.singular_points[j.a].id));
      }
    }, "verify points");
    // Pass 2: pieces.
    std::vector<std::pair<std::size_t, std::size_t>> pj;
    if (ctx.opt.pieces)
      for (std::size_t a = 0; a < rep.arcs.size(); ++a)
        for (std::size_t k = 0; k + 1 < rep.arcs[a].vertices.size(); ++k) pj.push_back({a, k});
    std::vector<ItemResult> pieces(pj.size());
    parallel(pj.size(), [&](std::size_t i) {
      pieces[i] = guarded([&] { return piece(pj[i].first, pj[i].second); }, make_item(ItemKind::piece, rep.arcs[pj[i].first].id, int(pj[i].second)));
      if (pieces[i].certified) {
        pieces[i].reason = stated_hausdorff_refusal(rep, rep.arcs[pj[i].first].vertices[pj[i].second], pieces[i].hausdorff, ctx.opt);
        pieces[i].certified = pieces[i].reason.empty();
      }
    }, "verify pieces");
    // Pass 3: in report order, each arc's vertices, pieces and the arc itself.
    std::size_t vi = 0, pi = 0;
    for (std::size_t a = 0; a < rep.arcs.size(); ++a) {
      ItemResult arc = make_item(ItemKind::arc, rep.arcs[a].id, rep.arcs[a].id);
      arc.certified = true;
      std::string why;
      int bad_v = 0, bad_p = 0;
      for (std::size_t k = 0; k < rep.arcs[a].vertices.size(); ++k, ++vi) {
        const ItemResult& r = point[vi];
        arc.radius = std::max(arc.radius, r.radius);
        arc.radius_q = std::max(arc.radius_q, r.radius_q);
        if (!r.certified) ++bad_v;
        out.push_back(r);
      }
      if (ctx.opt.pieces)
        for (std::size_t k = 0; k + 1 < rep.arcs[a].vertices.size(); ++k, ++pi) {
          const ItemResult& r = pieces[pi];
          arc.hausdorff = std::max(arc.hausdorff, r.hausdorff);
          arc.boxes += r.boxes;
          if (!r.certified) ++bad_p;
          out.push_back(r);
        }
      if (!arcs[a].bad.empty()) arc.reason = "no unique solution: " + arcs[a].bad;
      else if (bad_v || bad_p)
        arc.reason = std::to_string(bad_v) + " vertices and " + std::to_string(bad_p) + " pieces not certified";
      else if (rep.arcs[a].vertices.empty()) arc.reason = "no unique solution: the arc has no vertex";
      else if (!ctx.opt.pieces) arc.reason = "no unique solution: pieces not verified (--no-pieces)";
      arc.certified = arc.reason.empty();
      if (!rep.arcs[a].vertices.empty()) {
        arc.x = rep.arcs[a].vertices.front().x;
        arc.y = rep.arcs[a].vertices.front().y;
      }
      out.push_back(arc);
      if constexpr (n > 6)
        if (needs_border(a) || (arcs[a].bad.size() && rep.arcs[a].border == workspace::BorderRole::outer)) out.push_back(border_item(a));
    }
    for (; vi < point.size(); ++vi) out.push_back(point[vi]);
  }
};

}  // namespace catena::verify::detail
