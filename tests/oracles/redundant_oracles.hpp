// Computations the tests compare the library with, for robots with more than 6 cables. They are
// no part of a library: nothing in catena needs them, and each is an independent way to the
// quantity a test checks.
//
//   minmax_multipliers(model, C, q, active)
//                     the KKT multipliers lambda of min s s.t. H_i <= s (i in active) at a
//                     given IK solution q: the least-squares solution of
//                       sum_i lambda_i grad_q H_i / (m g)^2 + J_q^T mu = 0,  sum_i lambda_i = 1
//                     (3n + 1 equations, |active| + 2n + 6 unknowns: square for n = 8 and three
//                     active cables). At a border point with three cables at T the pose is on the
//                     outer border (the margin equals T there, locally) when every lambda_i >= 0.
//   certified_minmax_multipliers(model, C, qbox, active)
//                     the same linear system with its matrix enclosed over an interval box of q
//                     (e.g. a certified border point), solved by the interval Krawczyk operator
//                     for linear systems (solvers/linear.hpp): an enclosure of every lambda, so
//                     their signs are certified when no enclosure contains 0. Square case only
//                     (|active| = n - 5). The pose may be a point or an interval box. A local, first-order
//                     condition: lambda > 0 says the margin restricted to this sheet of the
//                     variety has a KKT point at T there; another sheet may still do better.
//   solve_ik_fixed_l0(model, C, fixed, L0, q0)
//                     Newton on IkFixedSystem<n, n - 6> from q0 (the fixed entries of q0 are
//                     overwritten): the IK with n - 6 unstrained lengths fixed, square.
//   certified_particular_ik(model, C, q)
//                     the paper's particular solution: for each set of n - 6 cables (pairs for
//                     n = 8, in lexicographic order), fix their L0 at the values of the floating
//                     solution q, refine by Newton and certify the square system by Krawczyk
//                     (solvers/krawczyk.hpp verify_root, outward-rounded Interval). The first
//                     certified set is returned; `tried` counts the sets tested.
// Cables are 0-based, as in robots/redundant.hpp.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "catena/interval/interval.hpp"
#include "catena/robots/model.hpp"

namespace catena {

struct MinMaxMultipliers {
  bool ok = false;
  std::vector<double> lambda;  // per active cable, in the order given; sum 1
  std::vector<double> mu;      // 2n + 6
  double residual = 0.0;       // |stationarity|_inf of the least-squares solution
};

MinMaxMultipliers minmax_multipliers(const CdprModel& model, const Eigen::Vector3d& C,
                                     const std::vector<double>& q, const std::vector<int>& active);

struct CertifiedMultipliers {
  bool certified = false;          // every enclosure below is proven
  std::string status;
  std::vector<Interval> lambda;    // per active cable
  // +1: lambda_i > 0 proven, -1: lambda_i < 0 proven, 0: undecided (or not certified)
  std::vector<int> sign;
  bool all_positive() const {
    if (!certified) return false;
    for (int s : sign)
      if (s != 1) return false;
    return true;
  }
};

CertifiedMultipliers certified_minmax_multipliers(const CdprModel& model, const Eigen::Vector3d& C,
                                                  const std::vector<Interval>& qbox,
                                                  const std::vector<int>& active);
// The same over an interval pose (a certified border point's box has x or y as an interval).
CertifiedMultipliers certified_minmax_multipliers(const CdprModel& model, const std::array<Interval, 3>& C,
                                                  const std::vector<Interval>& qbox,
                                                  const std::vector<int>& active);

// q0: 3n; returns false (q untouched) when Newton does not reach |f|_inf <= 1e-10.
bool solve_ik_fixed_l0(const CdprModel& model, const Eigen::Vector3d& C, const std::vector<int>& fixed,
                       const std::vector<double>& L0, std::vector<double>& q);

struct ParticularIk {
  bool certified = false;
  std::string status;
  std::vector<int> fixed;          // the n - 6 cables whose L0 is fixed (0-based)
  std::vector<double> fixed_L0;    // their values [m]
  std::vector<double> q;           // Newton point of the square system, 3n
  std::vector<Interval> box;       // 3n: contains a solution (point intervals at the fixed L0)
  std::vector<Interval> uniqueness;  // 3n: the solution is the only one with those L0 here
  int tried = 0;
};

ParticularIk certified_particular_ik(const CdprModel& model, const Eigen::Vector3d& C,
                                     const std::vector<double>& q);

}  // namespace catena
