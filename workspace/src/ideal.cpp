// The ideal-cable IK: straight cables, tensions from one linear solve of the equilibrium.
#include <Eigen/LU>

#include "catena/robots/systems.hpp"
#include "catena/solvers/newton.hpp"
#include "catena/workspace/tracer.hpp"

namespace catena::workspace {

namespace {
// Unit vector from A_i to B_i and its length.
void cable_direction(const CdprModel& m, int i, double x, double y, double z, Eigen::Vector3d& e, double& l) {
  const Eigen::Vector3d B = Eigen::Vector3d(x, y, z) + m.r[i];
  e = B - m.A[i];
  l = e.norm();
  e /= l;
}
}  // namespace

std::optional<Eigen::Matrix<double, 6, 1>> ideal_tensions(const CdprModel& m, double x, double y, double z) {
  if (m.n() != 6) return std::nullopt;
  // The cable pulls the platform with -tau e_i at r_i: sum -tau_i (e_i, r_i x e_i) + (f, m) = 0.
  Eigen::Matrix<double, 6, 6> W;
  for (int i = 0; i < 6; ++i) {
    Eigen::Vector3d e;
    double l;
    cable_direction(m, i, x, y, z, e, l);
    W.block<3, 1>(0, i) = e;
    W.block<3, 1>(3, i) = m.r[i].cross(e);
  }
  Eigen::Matrix<double, 6, 1> w;
  w << m.f_ext, m.m_ext;
  Eigen::FullPivLU<Eigen::Matrix<double, 6, 6>> lu(W);
  if (!lu.isInvertible()) return std::nullopt;
  return Eigen::Matrix<double, 6, 1>(lu.solve(w));
}

std::optional<std::array<double, 18>> ideal_solution(const CdprModel& m, double x, double y, double z) {
  const auto tau = ideal_tensions(m, x, y, z);
  if (!tau) return std::nullopt;
  std::array<double, 18> q;
  for (int i = 0; i < 6; ++i) {
    Eigen::Vector3d e;
    double l;
    cable_direction(m, i, x, y, z, e, l);
    const double d = std::hypot(e.x(), e.y());
    q[3 * i] = (*tau)(i) * d;       // Fx: the horizontal part of tau e, towards B
    q[3 * i + 1] = (*tau)(i) * e.z();
    q[3 * i + 2] = l;
  }
  return q;
}

std::optional<std::array<double, 18>> float_ik(const CdprModel& m, double x, double y, double z) {
  auto q = ideal_solution(m, x, y, z);
  if (!q) return std::nullopt;
  const BorderSystem<6, 0> ik(m, {}, Eigen::Vector3d(x, y, z));
  NewtonOptions o;
  o.damped = true;
  o.max_iterations = 100;
  const NewtonResult r = newton(ik, *q, o);
  if (!r.converged || r.residual > 1e-9) return std::nullopt;
  return q;
}

}  // namespace catena::workspace
