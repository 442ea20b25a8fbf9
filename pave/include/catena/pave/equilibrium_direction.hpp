// The search for the wrench direction of an outside certificate (robots/force_bound.hpp).
//
//   equilibrium_direction(model, x, y, z, T, tension_at_A)
//                     a direction dir (force, moment; platform weights) with
//                     equilibrium_bound(model, [x], [y], z, T, tension_at_A, dir) < 0, proved at
//                     the point pose; none when the relaxed equilibrium (every cable's force in its
//                     sector) is feasible there, or the search fails.
//
// How: each sector is replaced by a polygon that contains it (the origin, the arc's two ends and
// the k corners of its tangents at k + 1 equally spaced points), so the admissible wrenches of cable i are the convex hull
// of 0 and the columns c_ij = w_i(v_ij). Equilibrium within the polygons is the linear system
//   sum_ij mu_ij c_ij = -w_ext,  sum_j mu_ij + sigma_i = 1 (each cable),  mu, sigma >= 0,
// M mu = e. Non-negative least squares (Lawson-Hanson, deterministic, finite) gives the residual
// rho = e - M mu* with M^T rho <= 0 and e . rho = |rho|^2. When rho != 0, dir = rho's first six
// entries is a Farkas certificate: dir . c_ij <= t_i = -rho_{6+i}, t_i >= 0, so
// dir . (sum_i w_i + w_ext) <= sum_i t_i + dir . w_ext = -|rho|^2 < 0 for every force in the
// polygons, hence in the sectors. The rigorous bound at the point decides.
#pragma once

#include <array>
#include <optional>

#include "catena/robots/model.hpp"

namespace catena::pave {

std::optional<std::array<double, 6>> equilibrium_direction(const CdprModel& model, double x, double y, double z,
                                                           double T, bool tension_at_A);

}  // namespace catena::pave
