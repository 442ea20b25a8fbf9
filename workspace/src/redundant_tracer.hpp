// The tracer of section IV (n > 6 cables), shared by its stage files: redundant_extremal.cpp
// (IV-B, extremal moves with fixed unstrained lengths), redundant_tracer.cpp (border arcs and the
// run), redundant_roles.cpp (the KKT split and the arcs' roles). Internal to workspace/.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "catena/robots/systems.hpp"
#include "catena/workspace/geometry.hpp"
#include "catena/workspace/redundant.hpp"
#include "tracer_base.hpp"

namespace catena::workspace::redundant {

template <int n>
class RedundantTracer : detail::TracerBase<n, RedundantTracer<n>> {
  using Base = detail::TracerBase<n, RedundantTracer<n>>;
  friend Base;
  using Base::cons_, Base::model_, Base::opt_, Base::rep_, Base::sopt_, Base::tests_;
  using Base::arc_leading_, Base::arc_limits, Base::completion, Base::end_constraints_, Base::leading_name;
  using Base::cables_pull, Base::first_violated, Base::say, Base::violation;

 public:
  static constexpr int Q = 3 * n;
  static constexpr int K = n - 5;  // leading cables of a border arc
  using Qv = std::array<double, Q>;
  using Z = std::array<double, Q + 1>;  // an arc point: q and the free coordinate
  using ArcSys = BorderSystem<n, K>;
  using EndSys = BorderSystem<n, K + 1>;

  RedundantTracer(const Robot& robot, const TraceOptions& opt) : Base(robot, opt) {}

  Report run();

 private:
  using typename Base::Extremal;
  struct Candidate {
    int subset = -1;
    double eps = 0.0;       // the step tried (signed)
    double progress = 0.0;  // |distance| reached along the axis
    int hit = -1;           // the constraint whose bound the step crosses (-1: none)
    double t = 1.0;         // where, as a fraction of the step
  };

  bool inside_except(const double* q, const std::vector<int>& skip, double tol = 1e-9) const {
    if (!cables_pull(q)) return false;
    for (int c = 0; c < int(cons_.size()); ++c)
      if (std::find(skip.begin(), skip.end(), c) == skip.end() && violation(c, q) > tol) return false;
    return true;
  }
  std::vector<double> q_floor(const std::vector<int>& fixed_cables, int extra) const {
    std::vector<double> f;
    for (int i = 0; i < n; ++i) {
      const bool fixed = std::find(fixed_cables.begin(), fixed_cables.end(), i) != fixed_cables.end();
      const int off = fixed_offset();
      if (!(fixed && off == 0)) f.push_back(10.0);
      f.push_back(10.0);
      if (!(fixed && off == 2)) f.push_back(1.0);
    }
    for (int k = 0; k < extra; ++k) f.push_back(1.0);
    return f;
  }
  // The fixed unknown of a move: L0 for sagging cables (the paper's), Fx for ideal ones.
  int fixed_offset() const { return opt_.ideal ? 0 : 2; }
  ArcSys arc_system(const std::vector<int>& lead, int axis, double fixed) const {
    Eigen::Vector3d C(0.0, 0.0, opt_.z);
    C[1 - axis] = fixed;
    return ArcSys(model_, arc_limits(lead), C, axis);
  }

  Qv start_solution();
  template <int a>
  int move(double& p, Qv& q, std::vector<int>& active, int axis, double sign, double fixed, double eps0,
           bool& certified, Z& border);
  void extremal_search(const Qv& q0, int axis, double sign, std::vector<Extremal>& out);
  void trace_arc_from(int branch, const std::vector<int>& lead, const Z& z0, int axis, double fixed,
                      const std::string& start, bool both_ways, P2 dir, int from_end_point);
  double margin_at(double x, double y) const;
  bool inside_witness(double x, double y) const;
  double lower_tensions(const Eigen::Vector3d& C, std::vector<double>& q) const;
  int local_kkt_sign(const std::vector<int>& lead, const Vertex& v) const;
  void split_by_kkt();
  void classify();

  std::vector<std::vector<int>> kkt_;             // per arc, local_kkt_sign at each vertex
  // The last certified move of the extremal search (move<a>): where it started, its fixed
  // cables (subset) and active constraints, the point and tangent there; and the step its test
  // proposes next (0: none).
  struct MoveMemory {
    int a = -1, subset = -1;
    std::vector<int> active;
    int axis = -1;
    double p = 0.0;
    std::vector<double> x, dx;
  } last_move_;
  double next_eps_ = 0.0;
};

// The one n > 6 the tracer offers (trace_redundant); each stage file instantiates its members for it.
inline constexpr int kCables = 8;

}  // namespace catena::workspace::redundant
