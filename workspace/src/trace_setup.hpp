// What the 6-cable tracer and the n > 6 tracer set up the same way from a TraceOptions: the
// constraints that can bound the slice, the step options, and the report's header (robot, slice,
// anchors). Internal to workspace/.
#pragma once

#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "catena/robots/model.hpp"
#include "catena/robots/robot.hpp"
#include "catena/workspace/report.hpp"
#include "catena/workspace/step.hpp"
#include "catena/workspace/tracer.hpp"

namespace catena::workspace::detail {

// An ideal cable's IK degenerates as its tension vanishes: its lower bound is a border too.
inline constexpr double kSlackTension = 1.0;  // [N]

// A constraint that can bound the workspace: violation = sign * limit_residual, <= 0 inside.
struct Constraint {
  Leading lead;
  Limit lim;
  double sign = 1.0;  // the altitude and slack residuals are >= 0 inside
};

inline std::vector<Constraint> border_constraints(const TraceOptions& opt, int n) {
  std::vector<Constraint> cons;
  for (int j = 0; j < n; ++j)
    cons.push_back({{ConstraintKind::tension, j + 1}, {opt.exact_tension ? LimitKind::tension_a : LimitKind::tension_b, j, opt.T}, 1.0});
  if (opt.ideal)
    for (int j = 0; j < n; ++j) cons.push_back({{ConstraintKind::slack, j + 1}, {LimitKind::tension_b, j, kSlackTension}, -1.0});
  if (std::isfinite(opt.L_max))
    for (int j = 0; j < n; ++j) cons.push_back({{ConstraintKind::length, j + 1}, {LimitKind::length, j, opt.L_max}, 1.0});
  if (std::isfinite(opt.h_min))
    for (int j = 0; j < n; ++j) cons.push_back({{ConstraintKind::altitude, j + 1}, {LimitKind::altitude, j, opt.h_min}, -1.0});
  return cons;
}

inline StepOptions step_options(const TraceOptions& opt) {
  StepOptions s;
  s.certify = opt.certified;
  s.eps_max = opt.step;
  s.eps_min = opt.certified ? opt.step_min : std::max(opt.step_min, opt.step * 1e-4);
  s.cancelled = opt.cancelled;
  return s;
}

// The robot with the slice's cable model (ideal cables when asked).
inline Robot traced_robot(const Robot& robot, const TraceOptions& opt) {
  Robot r = robot;
  if (opt.ideal)
    for (Cable& c : r.cables) c.ideal = true;
  return r;
}

inline void fill_header(Report& rep, const Robot& robot, const CdprModel& model, const TraceOptions& opt) {
  rep.robot = robot.name;
  rep.cables = model.n();
  Slice& s = rep.slice;
  s.z = opt.z;
  const Eigen::Matrix3d R = model.R;
  s.orientation.assign({R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)});
  s.T = opt.T;
  s.start_x = opt.start_x;
  s.start_y = opt.start_y;
  s.L_max = std::isfinite(opt.L_max) ? opt.L_max : 0.0;
  s.has_h = std::isfinite(opt.h_min);
  s.h = s.has_h ? opt.h_min : 0.0;
  s.model = opt.ideal ? CableModel::ideal : CableModel::sagging;
  s.tension = opt.exact_tension ? TensionForm::A : TensionForm::B;
  s.certified = opt.certified;
  s.step = opt.step;
  for (const auto& a : model.A) rep.anchors.push_back({a.x(), a.y(), a.z()});
}

}  // namespace catena::workspace::detail
