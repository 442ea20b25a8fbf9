// Crossings of border arcs for n > 6 cables: polyline intersections, refined on the crossing
// system (two IK solutions at one pose), certified by Kantorovich. See redundant_crossings.hpp.
#include "redundant_crossings.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "catena/solvers/kantorovich.hpp"
#include "catena/solvers/newton.hpp"
#include "catena/workspace/geometry.hpp"
#include "catena/workspace/step.hpp"
#include "follow.hpp"
#include "redundant_systems.hpp"

namespace catena::workspace::detail {

namespace {

// Two IK solutions are one when they agree to this (relative, floored) distance. Along an arc
// the solution changes by about 0.3 per metre (COGIRO), so 1e-3 is a millimetre of arc.
constexpr double kSameSolution = 1e-3;
// A refined solution is the arc's when it agrees with the arc's interpolated solution nearby.
constexpr double kOnArcQ = 2e-2;
// Two refined crossings are the same when pose and both solutions agree to this.
constexpr double kSameCrossing = 1e-7;

template <int n>
class Lister {
 public:
  static constexpr int Q = 3 * n;
  static constexpr int K = n - 5;
  using Sys = CrossingSystem<n>;
  using U = std::array<double, Sys::N>;

  Lister(const CdprModel& model, const std::vector<Constraint>& cons, const RedundantCrossingOptions& opt, Report& rep)
      : model_(model), cons_(cons), opt_(opt), rep_(rep) {}

  RedundantCrossingStats run();

 private:
  struct ArcData {
    const Arc* arc = nullptr;
    std::vector<int> lead;  // indices into cons_, in the arc's order
    Polyline line;
  };

  void say(const std::string& msg) const {
    if (opt_.progress) opt_.progress("crossings", msg);
  }
  double violation(int c, const double* q) const { return cons_[c].sign * model_.limit_residual(cons_[c].lim, q); }
  // The solution q at the pose of an arc: every constraint that does not lead the arc within its
  // bound, every Fx and L0 positive (floating point: verify proves it over the crossing's box).
  bool inside_except(const double* q, const std::vector<int>& lead) const {
    for (int i = 0; i < n; ++i)
      if (!(q[3 * i] > 0.0 && q[3 * i + 2] > 0.0)) return false;
    for (int c = 0; c < int(cons_.size()); ++c)
      if (std::find(lead.begin(), lead.end(), c) == lead.end() && !(violation(c, q) <= 1e-9)) return false;
    return true;
  }
  std::vector<double> interpolate(const Arc& a, std::size_t i, double t) const {
    std::vector<double> q(Q);
    for (int k = 0; k < Q; ++k) q[k] = a.vertices[i].q[k] + t * (a.vertices[i + 1].q[k] - a.vertices[i].q[k]);
    return q;
  }
  // How far the solution q at pose p is from the arc's own (interpolated) solutions at the
  // pieces of the arc that pass within opt_.on_arc of p; +inf when none does.
  double off_arc(const ArcData& d, const P2& p, const double* q) const {
    double best = INFINITY;
    for (std::size_t i = 0; i + 1 < d.line.size(); ++i) {
      const P2 &a = d.line[i], &b = d.line[i + 1];
      if (distance_to_segment(p, a, b) > opt_.on_arc) continue;
      const double rx = b[0] - a[0], ry = b[1] - a[1], l2 = rx * rx + ry * ry;
      const double t = l2 > 0.0 ? std::clamp(((p[0] - a[0]) * rx + (p[1] - a[1]) * ry) / l2, 0.0, 1.0) : 0.0;
      best = std::min(best, q_distance(interpolate(*d.arc, i, t).data(), q, Q));
    }
    return best;
  }
  bool duplicate(const U& u) const {
    for (const U& w : found_) {
      if (std::hypot(u[Sys::X] - w[Sys::X], u[Sys::Y] - w[Sys::Y]) > kSameCrossing) continue;
      const bool same = q_distance(u.data(), w.data(), Q) < kSameCrossing &&
                        q_distance(u.data() + Q, w.data() + Q, Q) < kSameCrossing;
      const bool swapped = q_distance(u.data(), w.data() + Q, Q) < kSameCrossing &&
                           q_distance(u.data() + Q, w.data(), Q) < kSameCrossing;
      if (same || swapped) return true;
    }
    return false;
  }
  void examine(const ArcData& A, const ArcData& B, const PolylineHit& h);
  bool certify(const Sys& sys, const U& u);

  const CdprModel& model_;
  const std::vector<Constraint>& cons_;
  const RedundantCrossingOptions& opt_;
  Report& rep_;
  RedundantCrossingStats st_;
  std::vector<U> found_;  // refined crossings listed so far
  std::vector<std::string> unsolved_;  // the intersections left undecided
  std::vector<std::string> joined_;    // refined to one solution on both arcs
};

// Kantorovich on the crossing system with balanced rows (the same zeros), and the two solutions
// proven distinct: the zero lies within r0 (scaled) of u, so a component where qa and qb differ
// by more than 2 r0 separates them.
template <int n>
bool Lister<n>::certify(const Sys& sys, const U& u) {
  std::vector<double> floor;
  for (int s = 0; s < 2; ++s)
    for (int i = 0; i < n; ++i) floor.insert(floor.end(), {10.0, 10.0, 1.0});
  floor.insert(floor.end(), {1.0, 1.0});
  const std::vector<double> scale = unknown_scale(u, floor);
  KantorovichOptions ko;
  ko.scale = scale;
  const KantorovichResult kr = kantorovich(balance_rows(sys, u, scale), u, ko);
  ++st_.tests;
  if (!kr.certified()) return false;
  for (int k = 0; k < Q; ++k) {
    const double d = std::exp2(std::round(std::log2(scale[k])));
    if (std::fabs(u[k] - u[Q + k]) > 2.0 * kr.r0 * d * (1.0 + 1e-6) + 1e-300) return true;
  }
  return false;
}

template <int n>
void Lister<n>::examine(const ArcData& A, const ArcData& B, const PolylineHit& h) {
  ++st_.hits;
  const std::vector<double> qa = interpolate(*A.arc, h.i, h.t), qb = interpolate(*B.arc, h.j, h.u);
  // The same IK solution on both arcs: a shared end-point, the vertex where an arc was split, or
  // two triplets that share a border point. Not a crossing of different solutions.
  if (q_distance(qa.data(), qb.data(), Q) < kSameSolution) {
    ++st_.same_solution;
    return;
  }
  Sys sys;
  sys.model = &model_;
  for (int j = 0; j < K; ++j) {
    sys.limits_a[j] = cons_[A.lead[j]].lim;
    sys.limits_b[j] = cons_[B.lead[j]].lim;
  }
  sys.z = opt_.z;
  U u;
  std::copy(qa.begin(), qa.end(), u.begin());
  std::copy(qb.begin(), qb.end(), u.begin() + Q);
  u[Sys::X] = h.p[0];
  u[Sys::Y] = h.p[1];
  NewtonOptions no;
  no.damped = true;
  no.max_iterations = 50;
  const NewtonResult nr = newton(sys, u, no);
  const P2 p{u[Sys::X], u[Sys::Y]};
  if (nr.converged && q_distance(u.data(), u.data() + Q, Q) < kSameSolution) {
    // Newton joined both solutions: a border point of both triplets (an end-point), not a
    // crossing of different solutions.
    ++st_.same_solution;
    ++st_.joined;
    std::ostringstream os;
    os.precision(6);
    os << "arcs " << A.arc->id << " x " << B.arc->id << " at (" << u[Sys::X] << ", " << u[Sys::Y] << ")";
    joined_.push_back(os.str());
    return;
  }
  bool solved = nr.converged;
  if (solved) {
    // A zero of the system that is not on both traced arcs (another sheet, or beyond an arc's
    // end) is not a crossing of these arcs: the intersection stays undecided.
    const bool on_a = off_arc(A, p, u.data()) < kOnArcQ && inside_except(u.data(), A.lead);
    const bool on_b = off_arc(B, p, u.data() + Q) < kOnArcQ && inside_except(u.data() + Q, B.lead);
    if (!(on_a && on_b)) {
      ++st_.off_arcs;
      solved = false;
    }
  }
  std::ostringstream os;
  os.precision(6);
  if (!solved) {
    // Undecided: no crossing of these arcs was found near the intersection of their chords. Near-
    // parallel arcs closer than the chords' error (COGIRO: arcs 0.3 to 1 mm apart over metres)
    // cross as polylines where the curves do not. Not listed as a crossing (it has no solution
    // to prove), said in the notes.
    ++st_.unsolved;
    os << "arcs " << A.arc->id << " x " << B.arc->id << " at (" << h.p[0] << ", " << h.p[1] << ")";
    unsolved_.push_back(os.str());
    say(os.str() + ": polylines cross, no crossing of the arcs found (undecided)");
    return;
  }
  if (duplicate(u)) {
    ++st_.duplicates;
    return;
  }
  Crossing cr;
  cr.id = int(rep_.crossings.size());
  cr.arcs = {A.arc->id, B.arc->id};
  cr.branches = {A.arc->branch, B.arc->branch};
  cr.solved = true;
  cr.x = p[0];
  cr.y = p[1];
  cr.q = {std::vector<double>(u.begin(), u.begin() + Q), std::vector<double>(u.begin() + Q, u.begin() + 2 * Q)};
  ++st_.solved;
  found_.push_back(u);
  if (opt_.certify && certify(sys, u)) {
    cr.certified = true;
    ++st_.certified;
  }
  os << "arcs " << A.arc->id << " x " << B.arc->id << " at (" << cr.x << ", " << cr.y << ")"
     << (cr.certified ? " certified" : " solved, not certified");
  say(os.str());
  rep_.crossings.push_back(std::move(cr));
  ++st_.listed;
}

template <int n>
RedundantCrossingStats Lister<n>::run() {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<ArcData> arcs;
  for (const Arc& a : rep_.arcs) {
    ArcData d;
    d.arc = &a;
    bool ok = a.leading.size() == std::size_t(K) && a.vertices.size() >= 2;
    for (const Leading& l : a.leading) {
      int c = -1;
      for (int k = 0; k < int(cons_.size()); ++k)
        if (cons_[k].lead.kind == l.kind && cons_[k].lead.cable == l.cable) c = k;
      ok = ok && c >= 0;
      d.lead.push_back(c);
    }
    for (const Vertex& v : a.vertices) {
      ok = ok && v.q.size() >= std::size_t(Q);
      d.line.push_back({v.x, v.y});
    }
    if (!ok) {
      ++st_.skipped_arcs;
      continue;
    }
    arcs.push_back(std::move(d));
  }
  for (std::size_t a = 0; a < arcs.size(); ++a)
    for (std::size_t b = a; b < arcs.size(); ++b)
      for (const PolylineHit& h : polyline_crossings(arcs[a].line, arcs[b].line)) {
        // An arc with itself: each pair of segments once, neighbours (a shared vertex) never.
        if (a == b && h.j <= h.i + 1) continue;
        if (a == b && arcs[a].arc->closed && h.i == 0 && h.j + 2 == arcs[a].line.size()) continue;
        examine(arcs[a], arcs[b], h);
      }
  st_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  rep_.counts["crossings"] = long(rep_.crossings.size());
  long certified = 0;
  for (const Crossing& c : rep_.crossings) certified += c.certified;
  rep_.counts["crossings_certified"] = certified;
  rep_.counts["crossing_hits"] = st_.hits;
  rep_.timings["crossings"] = st_.seconds;
  rep_.counts["crossing_hits_undecided"] = st_.unsolved;
  std::ostringstream os;
  os << "crossings (n > 6): " << st_.hits << " intersections of arc polylines; " << st_.same_solution
     << " with the same IK solution on both arcs (end-points, split vertices): not crossings; the others refined on "
        "the crossing system (" << Sys::N << " x " << Sys::N << ", x and y free): " << st_.listed << " crossings listed, "
     << st_.certified << " certified by Kantorovich, " << st_.solved - st_.certified << " solved but not certified; "
     << st_.duplicates << " refined to a crossing already listed; no probes";
  if (st_.skipped_arcs > 0)
    os << "; " << st_.skipped_arcs << " arcs skipped (fewer than two vertices, or not " << K
       << " leading constraints of the slice)";
  rep_.notes.push_back(os.str());
  if (!joined_.empty()) {
    std::ostringstream j;
    j << "crossings (n > 6): " << joined_.size()
      << " intersections of arc polylines refined to one IK solution on both arcs (a border point of both "
         "triplets, an end-point), not crossings: ";
    for (std::size_t k = 0; k < joined_.size(); ++k) j << (k ? ", " : "") << joined_[k];
    rep_.notes.push_back(j.str());
  }
  if (!unsolved_.empty()) {
    std::ostringstream u;
    u << "crossings (n > 6): " << unsolved_.size()
      << " intersections of arc polylines undecided, not listed as crossings: Newton on the crossing system found no "
         "crossing of both arcs near them (near-parallel arcs closer than the error of their chords cross as "
         "polylines where the curves need not; "
      << st_.off_arcs << " converged to a zero off the traced arcs): ";
    for (std::size_t k = 0; k < unsolved_.size(); ++k) u << (k ? ", " : "") << unsolved_[k];
    rep_.notes.push_back(u.str());
  }
  return st_;
}

}  // namespace

RedundantCrossingStats list_redundant_crossings(const CdprModel& model, const std::vector<Constraint>& cons,
                                                const RedundantCrossingOptions& opt, Report& rep) {
  if (model.n() != 8)
    throw std::invalid_argument("crossings of arcs for more than 6 cables: 8 cables, not " + std::to_string(model.n()));
  return Lister<8>(model, cons, opt, rep).run();
}

}  // namespace catena::workspace::detail
