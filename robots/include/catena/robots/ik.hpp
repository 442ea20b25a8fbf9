// Floating-point inverse kinematics at one pose (nothing here is certified: the certified
// enumeration of all IK solutions lives with the certified solvers).
//
//   ideal_ik(model, C)            q of the ideal-cable solution: for 6 cables the linear solve
//                                 of the ideal tensions along the unit vectors A_i - B_i; for
//                                 n > 6 the ideal tensions that minimise the largest one (Ipopt).
//   solve_ik(model, C)            from scratch: the ideal solution, then Newton (Eigen LU); when
//                                 Newton fails, KINSOL with a line search. For n > 6 the sagging
//                                 solution that minimises the largest tension at B (Ipopt; the
//                                 paper's "one particular solution"), polished by Newton.
//   solve_ik_from(model, C, q0)   from a neighbouring solution q0 (the tracer's case): Newton,
//                                 KINSOL if it fails; for n > 6 minimum-norm Gauss-Newton steps,
//                                 which stay on the branch of q0 (not the min-max solution).
//   describe_ik(model, C, q)      the per-cable report and the residuals of a given q.
// A pose with no IK solution (no convergence, or a cable that would have to push, Fx <= 0)
// throws PoseOutsideWorkspace: "pose (x,y,z) is outside the workspace: <why>".
// Supported cable counts: 6 and 8.
#pragma once

#include <Eigen/Core>
#include <stdexcept>
#include <string>
#include <vector>

#include "catena/robots/model.hpp"

namespace catena {

struct PoseOutsideWorkspace : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct CableReport {
  double Fx = 0.0, Fz = 0.0, L0 = 0.0;  // N, N, m
  double tension_B = 0.0;               // sqrt(H_j) [N]
  double tension_A = 0.0;               // the largest tension, at the winch [N]
  double lowest_z = 0.0;                // world altitude of the cable's lowest point [m]
};

struct IkSolution {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  std::vector<double> q;            // 3n unknowns, layout of model.hpp
  std::vector<CableReport> cables;  // 0-based
  double residual = 0.0;              // |f|_inf of the scaled IK residuals (model.hpp)
  double residual_cables = 0.0;       // max |x_b - d|, |z_b - h| [m]
  double residual_equilibrium = 0.0;  // max |force| / (m g), |moment| / (m g) [1, m]
  double max_tension = 0.0;           // largest tension at B [N]
  std::string method;                 // how it was found ("newton", "kinsol", "ipopt", ...)
};

struct IkOptions {
  int newton_iterations = 40;
  bool use_kinsol = true;        // fall back to KINSOL when Newton fails
  double residual_goal = 1e-10;  // |f|_inf a returned solution must reach
};

std::vector<double> ideal_ik(const CdprModel& model, const Eigen::Vector3d& C);
IkSolution solve_ik(const CdprModel& model, const Eigen::Vector3d& C, const IkOptions& opt = {});
IkSolution solve_ik_from(const CdprModel& model, const Eigen::Vector3d& C,
                         const std::vector<double>& q0, const IkOptions& opt = {});
IkSolution describe_ik(const CdprModel& model, const Eigen::Vector3d& C, const std::vector<double>& q,
                       const std::string& method = "");

}  // namespace catena
