// What the 6-cable tracer and the n > 6 tracer set up the same way from a TraceOptions: the slice
// and the constraints that bound it, the step options, and the report's header (robot, slice,
// anchors). Internal to workspace/.
#pragma once

#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "catena/report/report.hpp"
#include "catena/report/slice_constraints.hpp"
#include "catena/robots/model.hpp"
#include "catena/robots/robot.hpp"
#include "catena/workspace/step.hpp"
#include "catena/workspace/tracer.hpp"

namespace catena::workspace::detail {

using Constraint = SliceConstraint;

// The slice as the report states it.
inline Slice slice_of(const TraceOptions& opt, const CdprModel& model) {
  Slice s;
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
  return s;
}

inline std::vector<Constraint> border_constraints(const TraceOptions& opt, const CdprModel& model) {
  return slice_constraints(slice_of(opt, model), model.n());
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
  rep.slice = slice_of(opt, model);
  for (const auto& a : model.A) rep.anchors.push_back({a.x(), a.y(), a.z()});
}

}  // namespace catena::workspace::detail
