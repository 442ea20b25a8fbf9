// verify_paving: re-proves every cell of a paving (report/paving.hpp) from the certificate it
// carries (cell_proof.hpp), and the window's claim: a derived window must contain the bounding
// box of the points A_i - r_i (robots/force_bound.hpp), outside which no pose is in equilibrium.
// Undecided cells claim nothing and are counted. The paving's tiling of the window and its area
// sums are checked when it is read (paving_from_json_text).
#pragma once

#include <string>
#include <vector>

#include "catena/report/paving.hpp"
#include "catena/verify/verify.hpp"

namespace catena::verify {

struct RefusedCell {
  long index = 0;  // in the paving's cells
  std::string reason;
};

struct PavingVerification {
  long inside = 0, outside = 0, undecided = 0;  // cells proven as stated (undecided: counted)
  std::vector<RefusedCell> refused;             // cells whose proof fails, in order
  bool window_proven = true;                    // false: a derived window misses part of the hull
  std::string window_reason;
  bool all_proven() const { return refused.empty() && window_proven; }
};

// options: robot / robot_file, threads and progress are used. Throws InputError when the robot
// does not match the paving.
PavingVerification verify_paving(const workspace::Paving& paving, const VerifyOptions& options);

}  // namespace catena::verify
