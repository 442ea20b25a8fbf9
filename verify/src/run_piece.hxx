// Pass 2 of the verifier: one piece of an arc between two vertices, by the family of its arc
// (border arc, singular curve, stationary piece). Included by the files that instantiate it.
#pragma once

#include "run.hpp"

namespace catena::verify::detail {

template <class I, int n>
ItemResult Runner<I, n>::piece(std::size_t ai, std::size_t k) {
  const ArcInfo& info = arcs[ai];
  if constexpr (n == 6)
    if (info.singular) return piece_of(info.sing, ai, k, {});
  if constexpr (n > 6)
    if (info.stationary) {
      if (info.stationary == 1) return stationary_piece<1>(info.st1, ai, k);
      return stationary_piece<kK2>(info.st2, ai, k);
    }
  if constexpr (n > 6)
    if (needs_border(ai)) {
      PieceTubes<ArcFam::N> keep;
      ItemResult it = piece_of(info.arc, ai, k, info.limits, &keep);
      if (it.certified) {
        psigns[ai][k] = arc_signs(ai, k, keep);
      } else {
        psigns[ai][k] = PieceSigns{};
        psigns[ai][k].reason = "piece " + std::to_string(k) + " is not certified";
      }
      return it;
    }
  return piece_of(info.arc, ai, k, info.limits);
}

}  // namespace catena::verify::detail
