// Ideal cables: massless and inextensible, straight from B_i to A_i. Their equilibrium is linear
// in the tensions t (N):  W(C) t + w = 0,  column i of W the wrench (e_i, r_i x e_i) of a unit
// tension, e_i = (A_i - B_i) / |A_i - B_i|, w = (f_ext, m_ext). The paper compares its sagging
// cables with this model (--ideal), and every IK of the toolkit starts from it.
//
//   ideal_wrench_matrix(model, C [, length]), ideal_wrench_matrix(A, r, C [, length])
//                     W, 6 x n; with `length`, also the cable lengths |A_i - B_i| (m).
//   ideal_q(model, C, t)
//                     the unknowns q (model.hpp layout) of straight cables with tensions t:
//                     Fx = t_i d_i / L_i and Fz = t_i (B_i - A_i)_z / L_i with d_i the horizontal
//                     distance from A_i to B_i, L0 = L_i.
//   ideal_tensions(model, C)
//                     6 cables: the one solution t of W t = -w; none where W is singular.
//   ideal_margin(model, C)
//                     any n: the linear program min tau s.t. W t = -w, 0 <= t_i <= tau, in
//                     platform weights (Ipopt as an LP, interior point, tol 1e-12; the active
//                     and slack sets are read from the tensions).
//   central_ideal_tensions(model, C, t_lo, t_hi)
//                     n > 6: the set {t in [t_lo, t_hi]^n : W t = -w} is a polytope of dimension
//                     n - 6; its most central point (the largest distance to every bound), by a
//                     shrinking grid over the kernel of W. None when no t lies strictly inside.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "catena/robots/model.hpp"

namespace catena {

Eigen::MatrixXd ideal_wrench_matrix(const CdprModel& model, const Eigen::Vector3d& C,
                                    std::vector<double>* length = nullptr);
// The same from the anchors A_i and the attachment offsets r_i = R b_i (world frame), for a robot
// that has no model yet (its file's checks).
Eigen::MatrixXd ideal_wrench_matrix(const std::vector<Eigen::Vector3d>& A, const std::vector<Eigen::Vector3d>& r,
                                    const Eigen::Vector3d& C, std::vector<double>* length = nullptr);

std::vector<double> ideal_q(const CdprModel& model, const Eigen::Vector3d& C, const Eigen::VectorXd& t);

std::optional<Eigen::Matrix<double, 6, 1>> ideal_tensions(const CdprModel& model, const Eigen::Vector3d& C);

struct IdealMargin {
  bool ok = false;
  std::string status;
  double margin = 0.0;           // min over tensions balancing the wrench of max_i tau_i [N]
  std::vector<double> tension;   // the argmin tau [N]
  std::vector<int> active;       // cables with tau_i = margin (within 1e-6 relative)
  std::vector<int> slack;        // cables with tau_i = 0 (within 1e-6 of the margin)
};

IdealMargin ideal_margin(const CdprModel& model, const Eigen::Vector3d& C);

std::optional<Eigen::VectorXd> central_ideal_tensions(const CdprModel& model, const Eigen::Vector3d& C,
                                                      double t_lo, double t_hi);

}  // namespace catena
