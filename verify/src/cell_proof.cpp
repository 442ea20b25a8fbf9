// The proofs of a paving's cells (cell_proof.hpp).
#include "catena/verify/cell_proof.hpp"

#include "catena/robots/force_bound.hpp"
#include "catena/robots/systems.hpp"
#include "catena/solvers/linear.hpp"
#include "catena/solvers/parametric_krawczyk.hpp"

namespace catena::verify {

namespace {

using workspace::Cell;

template <int n>
CellProof inside_n(const CdprModel& model, const workspace::Slice& slice,
                   const std::vector<workspace::SliceConstraint>& constraints, const Cell& cell) {
  constexpr int k = n - 6;
  using Family = IkSliceFamily<n, k>;
  constexpr int M = Family::M;
  const workspace::InsideCertificate& c = cell.inside;
  if (int(c.fixed.size()) != k || int(c.L0.size()) != k || int(c.u.size()) != M || int(c.du_dx.size()) != M ||
      int(c.du_dy.size()) != M || int(c.du_dxx.size()) != M || int(c.du_dxy.size()) != M ||
      int(c.du_dyy.size()) != M || int(c.radius.size()) != M)
    return {false, "the certificate's sizes do not match the robot's cables"};
  std::array<int, k> fixed{};
  std::array<double, k> L0{};
  for (int j = 0; j < k; ++j) {
    fixed[j] = c.fixed[j] - 1;
    L0[j] = c.L0[j];
    if (fixed[j] < 0 || fixed[j] >= n || (j > 0 && fixed[j] <= fixed[j - 1]))
      return {false, "the fixed cables are not increasing in 1..n"};
  }
  const Family fam(model, slice.z, fixed, L0);
  std::array<double, M> u0, R;
  std::array<std::array<double, 2>, M> G;
  Curvature<M, 2> H;
  for (int i = 0; i < M; ++i) {
    u0[i] = c.u[i];
    G[i] = {c.du_dx[i], c.du_dy[i]};
    H[i] = {c.du_dxx[i], c.du_dxy[i], c.du_dyy[i]};
    R[i] = c.radius[i];
    if (!(R[i] > 0.0)) return {false, "a radius is not positive"};
  }
  const std::array<double, 2> p0 = cell_centre(cell);
  const Box<Interval, 2> Pb = {Interval(cell.x0, cell.x1), Interval(cell.y0, cell.y1)};
  const auto cert = parametric_krawczyk<Interval, Family, 2>(fam, u0, G, H, p0, Pb, R, kResidualSplits);
  switch (cert.outcome) {
    case ParametricOutcome::certified: break;
    case ParametricOutcome::no_contraction: return {false, "Krawczyk's operator does not map the cell's boxes into themselves"};
    case ParametricOutcome::singular: return {false, "the IK Jacobian at the centre is numerically singular"};
    case ParametricOutcome::not_evaluable: return {false, "the IK is not bounded over the cell"};
  }
  const std::array<Interval, 3 * n> q = fam.ik.expand(cert.enclosure);
  if (CellProof a = admissible_over(model, slice, constraints, q.data()); !a.proven) return a;
  if constexpr (k == 0) {
    const auto s = determinant_sign<M>(cert.Y);
    if (!s) return {false, "the sign of det J_q is not proven"};
    if (*s != c.sheet) return {false, "the sheet (sign of det J_q) differs from the certificate's"};
  } else if (c.sheet != 0) {
    return {false, "a sheet is stated for a robot of more than 6 cables"};
  }
  return {true, ""};
}

}  // namespace

CellProof admissible_over(const CdprModel& model, const workspace::Slice& slice,
                          const std::vector<workspace::SliceConstraint>& constraints, const Interval* q) {
  const double Lb = length_bound(slice);
  for (int i = 0; i < model.n(); ++i) {
    if (!(q[3 * i].lo() > 0.0)) return {false, "Fx_" + std::to_string(i + 1) + " > 0 is not proven"};
    if (!(q[3 * i + 2].lo() > 0.0 && q[3 * i + 2].hi() < Lb))
      return {false, "0 < L0_" + std::to_string(i + 1) + " < " + std::to_string(Lb) + " m is not proven"};
  }
  for (const auto& sc : constraints) {
    const Interval r = Interval(sc.sign) * model.limit_residual(sc.lim, q);
    if (!(r.hi() < 0.0))
      return {false, std::string(workspace::to_string(sc.lead.kind)) + " of cable " + std::to_string(sc.lead.cable) +
                         " is not proven strictly inside its bound"};
  }
  return {true, ""};
}

CellProof prove_inside(const CdprModel& model, const workspace::Slice& slice,
                       const std::vector<workspace::SliceConstraint>& constraints, const Cell& cell) {
  if (cell.kind != workspace::CellKind::inside) return {false, "not an inside cell"};
  switch (model.n()) {
    case 6: return inside_n<6>(model, slice, constraints, cell);
    case 8: return inside_n<8>(model, slice, constraints, cell);
    default: return {false, "cells are proven for robots of 6 or 8 cables"};
  }
}

CellProof prove_outside(const CdprModel& model, const workspace::Slice& slice, const Cell& cell) {
  if (cell.kind != workspace::CellKind::outside) return {false, "not an outside cell"};
  const Interval x(cell.x0, cell.x1), y(cell.y0, cell.y1);
  const bool at_A = slice.tension == workspace::TensionForm::A;
  switch (cell.outside.reason) {
    case workspace::OutsideReason::equilibrium:
      if (equilibrium_bound(model, x, y, slice.z, slice.T, at_A, cell.outside.y) < 0.0) return {true, ""};
      return {false, "the direction does not prove that no force system balances the platform"};
    case workspace::OutsideReason::length: {
      const int i = cell.outside.cable - 1;
      if (i < 0 || i >= model.n()) return {false, "no such cable"};
      if (cable_cannot_reach(model, i, x, y, slice.z, slice.T, length_bound(slice))) return {true, ""};
      return {false, "cable " + std::to_string(i + 1) + " can reach the cell"};
    }
  }
  return {false, "unknown reason"};
}

}  // namespace catena::verify
