// The 6-cable tracer's floating-point IK: damped Newton from the ideal-cable solution.
#include "catena/robots/ideal.hpp"
#include "catena/robots/systems.hpp"
#include "catena/solvers/newton.hpp"
#include "catena/workspace/tracer.hpp"

namespace catena::workspace {

std::optional<std::array<double, 18>> float_ik(const CdprModel& m, double x, double y, double z) {
  const Eigen::Vector3d C(x, y, z);
  const auto tau = ideal_tensions(m, C);
  if (!tau) return std::nullopt;
  const std::vector<double> q0 = ideal_q(m, C, *tau);
  std::array<double, 18> q;
  std::copy(q0.begin(), q0.end(), q.begin());
  const BorderSystem<6, 0> ik(m, {}, C);
  NewtonOptions o;
  o.damped = true;
  o.max_iterations = 100;
  const NewtonResult r = newton(ik, q, o);
  if (!r.converged || r.residual > 1e-9) return std::nullopt;
  return q;
}

}  // namespace catena::workspace
