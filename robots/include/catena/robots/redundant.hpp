// Robots with more than 6 cables (paper section IV): at a pose the IK is an (n - 6)-dimensional
// variety, so whether the pose is in the workspace is told by the tension margin, the smallest
// largest tension over the variety.
//
//   tension_margin(model, C [, opt])      min over the IK variety of max_i t_i, with t_i the
//                     tension at B (sqrt H_i, the paper's) or at A (the exact largest, option
//                     `tension`); Ipopt with the exact Hessian of the Lagrangian (nested duals of
//                     the model), polished by Gauss-Newton. Returns the minimum, the argmin q,
//                     the active cables and the KKT multipliers. Not certified: a local minimum.
// Supported cable count: 8.
// Cables are 0-based here, 1-based in what a user sees.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "catena/interval/interval.hpp"
#include "catena/robots/model.hpp"

namespace catena {

struct TensionMarginOptions {
  LimitKind tension = LimitKind::tension_b;  // tension_b (H_j at B) or tension_a (T_A, exact)
  std::vector<double> q0;        // a start on or near the variety (3n); empty: the ideal min-max
  double active_tolerance = 1e-6;  // cable i is active when t_i >= (1 - tol) margin
  double tolerance = 1e-10;        // Ipopt's tol
  int max_iterations = 500;
};

struct TensionMargin {
  bool ok = false;
  std::string status;             // "solved", or why not
  double margin = 0.0;            // min over the IK variety of max_i t_i [N]
  std::vector<double> q;          // the argmin, 3n (model.hpp layout)
  std::vector<double> tension;    // t_i at q [N] (B or A as asked)
  std::vector<int> active;        // cables with t_i = margin (within active_tolerance), 0-based
  std::vector<double> multipliers;     // n: KKT multipliers of t_i^2 / (m g)^2 <= s; >= 0, sum 1
  std::vector<double> multipliers_ik;  // 2n + 6: multipliers of the IK residuals (model.hpp)
  double residual = 0.0;          // |IK(q)|_inf (scaled residuals of model.hpp)
  int iterations = 0;
};

TensionMargin tension_margin(const CdprModel& model, const Eigen::Vector3d& C,
                             const TensionMarginOptions& opt = {});

}  // namespace catena
