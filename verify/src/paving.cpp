// verify_paving (paving.hpp).
#include "catena/verify/paving.hpp"

#include <omp.h>

#include "catena/report/slice_constraints.hpp"
#include "catena/robots/force_bound.hpp"
#include "catena/verify/cell_proof.hpp"

namespace catena::verify {

PavingVerification verify_paving(const workspace::Paving& p, const VerifyOptions& options) {
  const Robot robot = robot_for_name(p.robot, options, "paving");
  const CdprModel model = model_for_slice(p.slice, p.cables, p.anchors, robot, "paving");
  const auto cons = workspace::slice_constraints(p.slice, model.n());
  PavingVerification v;
  if (p.window_source == workspace::WindowSource::derived) {
    const auto hull = equilibrium_window(model);
    if (!(p.window[0] <= hull[0] && p.window[1] >= hull[1] && p.window[2] <= hull[2] && p.window[3] >= hull[3])) {
      v.window_proven = false;
      v.window_reason = "the derived window does not contain the bounding box of the points A_i - r_i";
    }
  }
  const long N = long(p.cells.size());
  std::vector<CellProof> proofs(N);
  const int threads = std::max(1, options.threads);
#pragma omp parallel for schedule(dynamic, 16) num_threads(threads)
  for (long k = 0; k < N; ++k) {
    const workspace::Cell& c = p.cells[k];
    switch (c.kind) {
      case workspace::CellKind::inside: proofs[k] = prove_inside(model, p.slice, cons, c); break;
      case workspace::CellKind::outside: proofs[k] = prove_outside(model, p.slice, c); break;
      case workspace::CellKind::undecided: proofs[k] = {true, ""}; break;
    }
  }
  for (long k = 0; k < N; ++k) {
    if (!proofs[k].proven) {
      v.refused.push_back({k, proofs[k].reason});
      continue;
    }
    switch (p.cells[k].kind) {
      case workspace::CellKind::inside: ++v.inside; break;
      case workspace::CellKind::outside: ++v.outside; break;
      case workspace::CellKind::undecided: ++v.undecided; break;
    }
  }
  if (options.progress)
    options.progress("verify", std::to_string(v.inside) + " inside and " + std::to_string(v.outside) +
                                   " outside cells proven, " + std::to_string(v.refused.size()) + " refused, " +
                                   std::to_string(v.undecided) + " undecided");
  return v;
}

}  // namespace catena::verify
