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

using workspace::slice_of;
using workspace::traced_robot;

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

inline void fill_header(Report& rep, const Robot& robot, const CdprModel& model, const TraceOptions& opt) {
  rep.robot = robot.name;
  rep.cables = model.n();
  rep.slice = slice_of(opt, model);
  for (const auto& a : model.A) rep.anchors.push_back({a.x(), a.y(), a.z()});
}

}  // namespace catena::workspace::detail
