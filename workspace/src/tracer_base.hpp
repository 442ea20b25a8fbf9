// Private: what the border tracer holds and asks for every number of cables n: the model and the
// constraints of the slice, the report being built, and the tests on an IK solution q of a pose
// (3n unknowns: Fx, Fz, L0 per cable).
#pragma once

#include <algorithm>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "catena/report/report.hpp"
#include "catena/robots/model.hpp"
#include "catena/robots/robot.hpp"
#include "catena/workspace/step.hpp"
#include "catena/workspace/tracer.hpp"
#include "follow.hpp"
#include "trace_setup.hpp"

namespace catena::workspace::detail {

template <int n>
class TracerBase {
 public:
  static constexpr int Q = 3 * n;

 protected:
  TracerBase(const Robot& robot, const TraceOptions& opt)
      : opt_(opt), model_(traced_robot(robot, opt), opt.rpy), cons_(border_constraints(opt, model_)),
        sopt_(step_options(opt)) {
    fill_header(rep_, robot, model_, opt);
  }

  void say(const std::string& stage, const std::string& msg) {
    throw_if_cancelled(sopt_);
    if (opt_.progress) opt_.progress(stage, msg);
  }
  // Constraint c's violation at q: > 0 beyond its bound.
  double violation(int c, const double* q) const { return cons_[c].sign * model_.limit_residual(cons_[c].lim, q); }
  // Every cable pulls (Fx > 0) with a positive unstrained length.
  bool fx_positive(const double* q) const {
    for (int i = 0; i < n; ++i)
      if (!(q[3 * i] > 0.0 && q[3 * i + 2] > 0.0)) return false;
    return true;
  }
  // The first constraint (not in `skip`) that q_new violates, with the fraction of the step
  // [q_old, q_new] where its violation crosses 0.
  template <class Skip>
  std::optional<std::pair<int, double>> first_violated(const double* q_old, const double* q_new,
                                                       const Skip& skip) const {
    std::optional<std::pair<int, double>> best;
    for (int c = 0; c < int(cons_.size()); ++c) {
      if (std::find(skip.begin(), skip.end(), c) != skip.end()) continue;
      const double vn = violation(c, q_new);
      if (!(vn > 0.0)) continue;
      const double vo = std::min(violation(c, q_old), 0.0);
      const double t = vo == vn ? 1.0 : vo / (vo - vn);
      if (!best || t < best->second) best = {c, t};
    }
    return best;
  }
  // A vertex at (x, y) whose solution is the first nu unknowns of u.
  static Vertex make_vertex(double x, double y, const double* u, int nu, bool certified, double residual) {
    Vertex v;
    v.x = x;
    v.y = y;
    v.q.assign(u, u + nu);
    v.certified = certified;
    v.residual = residual;
    return v;
  }

  TraceOptions opt_;
  CdprModel model_;
  std::vector<Constraint> cons_;
  StepOptions sopt_;
  Report rep_;
  long tests_ = 0;  // Kantorovich tests run
};

}  // namespace catena::workspace::detail
