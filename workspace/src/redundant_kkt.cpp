// The stationary pieces of the border for n > 6 cables: see redundant_kkt.hpp. The split points
// and the run over the pieces; the pieces' families are compiled in redundant_kkt_<k>.cpp.
#include <cmath>
#include <sstream>

#include "redundant_kkt_pieces.hxx"

namespace catena::workspace::detail {

namespace pieces {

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
    const std::size_t cables = leading_.at(rep_.arcs[p.arc].id).size();
    if constexpr (K - 1 >= 1)
      if (int(cables) == K - 1) ok[i] = prove<K - 1>(p);
    if constexpr (K - 2 >= 1)
      if (int(cables) == K - 2) ok[i] = prove<K - 2>(p);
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

}  // namespace pieces

template <int n>
void trace_stationary_pieces(const StationaryInput& in, Report& rep, std::map<int, std::vector<int>>& leading,
                             std::vector<std::vector<int>>& kkt) {
  pieces::PieceTracer<n>(in, rep, leading, kkt).run();
}

template void trace_stationary_pieces<8>(const StationaryInput&, Report&, std::map<int, std::vector<int>>&,
                                         std::vector<std::vector<int>>&);

}  // namespace catena::workspace::detail
