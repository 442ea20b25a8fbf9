// Private: min s over z = (y, s) subject to c_l <= g(z) <= c_u and bounds, by Ipopt.
// Used for the "one particular solution" of the IK of robots with more than 6 cables.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace catena::detail {

struct MinMaxProblem {
  int nz = 0;  // variables; the last one is the objective s
  int ng = 0;  // constraints
  std::vector<double> z_lo, z_hi, g_lo, g_hi;
  std::function<void(const double* z, double* g)> g;
  std::function<void(const double* z, double* J)> jac;  // ng x nz, row-major
  bool linear = false;                                   // g linear: exact (zero) Hessian
  double tolerance = 1e-10;
};

struct MinMaxResult {
  bool ok = false;
  std::vector<double> z;
  std::string status;
};

MinMaxResult solve_minmax(const MinMaxProblem& p, const std::vector<double>& z0);

}  // namespace catena::detail
