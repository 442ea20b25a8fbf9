// The border item of an arc (n > 6): its role, proven from the multipliers along its pieces.
// Included by the files that instantiate it.
#pragma once

#include "run.hpp"

namespace catena::verify::detail {

// The multipliers over every tube part of every piece (arc_signs; add_signs on a stationary
// piece). Per part: "outer" when every lambda_j is proven > 0 (the margin of this sheet of the
// IK variety is T there, to first order: a KKT point of the min-max), "inside" when one lambda_j
// is proven < 0 (the multipliers are unique, the stationarity system being proven nonsingular
// over the part, so by Gordan's alternative a direction along the variety lowers every active
// v_j: the margin is < T, the pose strictly inside as far as these constraints go), else
// undecided. An "outer" arc is certified when every part is outer; at an end whose stop is
// "split" (or "multiplier" on a stationary piece: one multiplier reaches 0 there), the end part
// may instead prove that multiplier monotone (d lambda / ds of one sign: a simple zero),
// increasing into the arc and positive at the part's inner end: then it is positive on the arc
// up to its zero, which lies within the reported length of the end vertex (from the
// enclosure of lambda_j there and the derivative bound). An "interior" arc is certified when
// every part is inside. A "mixed" arc is not certified (its sign change lies in some part);
// the item says how much of it is proven outer and inside.
template <class I, int n>
ItemResult Runner<I, n>::border_item(std::size_t ai) const {
  const workspace::Arc& a = rep.arcs[ai];
  const ArcInfo& info = arcs[ai];
  ItemResult it = make_item(ItemKind::border, a.id, a.id);
  if (!a.vertices.empty()) {
    it.x = a.vertices.front().x;
    it.y = a.vertices.front().y;
  }
  if (!info.bad.empty()) {
    it.reason = "no unique solution: " + info.bad;
    return it;
  }
  if (!ctx.opt.pieces) {
    it.reason = "border: pieces not verified (--no-pieces)";
    return it;
  }
  if (psigns[ai].empty()) {
    it.reason = "border: the arc has no piece";
    return it;
  }
  for (std::size_t k = 0; k < psigns[ai].size(); ++k)
    if (!psigns[ai][k].done) {
      it.reason = "border: piece " + std::to_string(k) + ": " + psigns[ai][k].reason;
      return it;
    }
  // The tubes in the arc's order (vertex 0 to the last), with their piece.
  struct T {
    const TubeSigns* t;
    bool forward;  // parameter increases along the arc
  };
  std::vector<T> seq;
  for (std::size_t k = 0; k < psigns[ai].size(); ++k) {
    const PieceSigns& ps = psigns[ai][k];
    const int P = ps.P;
    const double sa = P == ArcFam::X ? a.vertices[k].x : a.vertices[k].y;
    const double sb = P == ArcFam::X ? a.vertices[k + 1].x : a.vertices[k + 1].y;
    const bool fwd = sa < sb;
    if (fwd)
      for (const auto& t : ps.tubes) seq.push_back({&t, true});
    else
      for (auto t = ps.tubes.rbegin(); t != ps.tubes.rend(); ++t) seq.push_back({&*t, false});
  }
  // A stationary piece is a claim of the outer border: its multipliers must be positive.
  const bool claim_outer = a.border == workspace::BorderRole::outer || info.stationary;
  double outer = 0.0, inside = 0.0, undecided = 0.0, total = 0.0;
  std::string split_note;
  for (std::size_t i = 0; i < seq.size(); ++i) {
    const TubeSigns& t = *seq[i].t;
    total += t.length;
    bool pos = true, neg = false;
    for (int j = 0; j < t.count; ++j) {
      pos = pos && t.lo[j] > 0.0;
      neg = neg || t.hi[j] < 0.0;
    }
    if (pos) {
      outer += t.length;
      continue;
    }
    if (neg) {
      inside += t.length;
      continue;
    }
    // A split end: the first tube of the arc (stop_backward) or the last (stop_forward).
    // (Or, on a stationary piece, an end where it meets the piece of one cable less: a
    // multiplier reaches 0 there too.)
    auto vanishes = [&](const workspace::Stop& stop) {
      return stop.kind == workspace::StopKind::split || (info.stationary && stop.kind == workspace::StopKind::multiplier);
    };
    const bool at_first = i == 0 && vanishes(a.stop_backward);
    const bool at_last = i + 1 == seq.size() && vanishes(a.stop_forward);
    if (claim_outer && (at_first || at_last)) {
      // Along the arc towards that end: the end is s1 of the tube when (at_last and forward) or
      // (at_first and backward).
      const bool end_at_s1 = at_last == seq[i].forward;
      bool ok = true;
      double eps = 0.0;
      std::string which;
      for (int j = 0; j < t.count && ok; ++j) {
        if (t.lo[j] > 0.0) continue;
        // Inner end positive; derivative of one sign, lambda decreasing towards the end.
        const double inner_lo = end_at_s1 ? t.start_lo[j] : t.end_lo[j];
        const bool decreasing_to_end = end_at_s1 ? t.dhi[j] < 0.0 : t.dlo[j] > 0.0;
        if (!(inner_lo > 0.0) || !decreasing_to_end) {
          ok = false;
          break;
        }
        // Its zero lies within |lambda_j at the end| / min |d lambda_j / ds| of the end (in s).
        const double end_mag = end_at_s1 ? std::max(std::fabs(t.end_lo[j]), std::fabs(t.end_hi[j]))
                                         : std::max(std::fabs(t.start_lo[j]), std::fabs(t.start_hi[j]));
        const double dmin = std::min(std::fabs(t.dlo[j]), std::fabs(t.dhi[j]));
        eps = std::max(eps, rounding::div_up(end_mag, dmin));
        which += (which.empty() ? "" : ", ") + std::string("lambda_") + std::to_string(j + 1);
      }
      if (ok) {
        outer += t.length;
        char b[256];
        std::snprintf(b, sizeof b,
                      "%s end at vertex %zu: %s decreases monotonically (simple zero) to 0 within %.3g m "
                      "(in %s) of the vertex, positive before",
                      workspace::to_string(at_last ? a.stop_forward : a.stop_backward).c_str(),
                      at_last ? a.vertices.size() - 1 : std::size_t(0), which.c_str(), eps,
                      psigns[ai][at_last ? psigns[ai].size() - 1 : 0].P == ArcFam::X ? "x" : "y");
        split_note += (split_note.empty() ? "" : "; ") + std::string(b);
        continue;
      }
    }
    undecided += t.length;
  }
  char b[320];
  std::snprintf(b, sizeof b,
                "multipliers over %zu tube parts, %.4g m of chord: all lambda > 0 over %.4g m, a lambda < 0 over %.4g m, "
                "undecided over %.4g m",
                seq.size(), total, outer, inside, undecided);
  std::string summary = b;
  if (!split_note.empty()) summary += "; " + split_note;
  if (info.stationary)
    summary += "; second-order condition not proven";
  else
    summary += "; lambda by Krawczyk on the stationarity system (linear in the multipliers) over the arc's tubes";
  const bool ok = claim_outer ? inside == 0.0 && undecided == 0.0
                  : a.border == workspace::BorderRole::interior ? outer == 0.0 && undecided == 0.0
                                                                : false;
  if (ok) {
    it.certified = true;
    it.note = summary;
  } else {
    it.reason = "border: the report says " + (info.stationary ? std::string("stationary") : workspace::to_string(a.border)) + "; " + summary;
  }
  return it;
}

}  // namespace catena::verify::detail
