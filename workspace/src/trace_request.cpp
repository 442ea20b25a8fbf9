#include "catena/workspace/trace_request.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "catena/robots/robot_checks.hpp"

namespace catena::workspace {

namespace {
double finite(double v, const std::string& opt) {
  if (!std::isfinite(v)) throw std::invalid_argument(opt + " must be a finite number");
  return v;
}
}  // namespace

Eigen::Vector3d slice_rpy(const Robot& r, const TraceRequest& a) {
  if (!a.rpy_deg) return r.slice.rpy;
  Eigen::Vector3d rpy;
  for (int k = 0; k < 3; ++k) {
    const double v = finite((*a.rpy_deg)[k], "--rpy");
    if (!(std::fabs(v) <= 360.0)) throw std::invalid_argument("--rpy: angles must lie in [-360, 360] degrees");
    rpy[k] = v * (M_PI / 180.0);  // as the robot file reader converts slice.rpy_deg
  }
  return rpy;
}

TraceOptions trace_options(const Robot& r, const TraceRequest& a) {
  if (r.n() != 6 && r.n() != 8)
    throw std::invalid_argument(r.name + ": the tracer handles robots of 6 or 8 cables, this one has " +
                                std::to_string(r.n()));
  TraceOptions o;
  o.z = a.z ? finite(*a.z, "--z") : r.slice.z;
  o.rpy = slice_rpy(r, a);
  o.T = a.T ? finite(*a.T, "--T") : r.tension_limit;
  if (const std::string p = tension_limit_problem(r, o.T); !p.empty()) throw std::invalid_argument("--T: " + p);
  o.start_x = r.slice.start.x();
  o.start_y = r.slice.start.y();
  if (a.start) {
    o.start_x = finite((*a.start)[0], "--start x");
    o.start_y = finite((*a.start)[1], "--start y");
  }
  if (const std::string p = pose_problem(r, {o.start_x, o.start_y, o.z}, o.rpy); !p.empty()) {
    char pose[96];
    std::snprintf(pose, sizeof pose, "(%g, %g, %g)", o.start_x, o.start_y, o.z);
    throw std::invalid_argument(std::string("the start pose ") + pose + ": " + p);
  }
  if (a.L_max && a.no_L_max) throw std::invalid_argument("--lmax and --no-lmax exclude each other");
  if (a.h_min && a.no_h_min) throw std::invalid_argument("--hmin and --no-hmin exclude each other");
  if (a.L_max) {
    o.L_max = finite(*a.L_max, "--lmax");
    if (!(o.L_max > 0.0 && o.L_max <= 1e4)) throw std::invalid_argument("--lmax must lie in (0, 1e4] m");
  } else if (!a.no_L_max) {
    o.L_max = r.slice.L_max;  // infinite: none
  }
  if (a.h_min) {
    o.h_min = finite(*a.h_min, "--hmin");
    if (!(std::fabs(o.h_min) <= 1e4)) throw std::invalid_argument("--hmin must lie in [-1e4, 1e4] m");
  } else if (!a.no_h_min) {
    o.h_min = r.slice.h_min;  // -infinite: none
  }
  o.ideal = a.ideal;
  o.certified = a.certified;
  o.exact_tension = a.exact_tension;
  // The certified step starts at a quarter of --step and halves down to step_min (1e-6 m), where a
  // failure means a singular point: a largest step near step_min would report singular points
  // everywhere, and one of a micrometre would take days.
  o.step = finite(a.step, "--step");
  if (!(o.step >= 0.01 && o.step <= 10.0)) throw std::invalid_argument("--step must lie in [0.01, 10] m");
  if (a.threads < 1 || a.threads > 256) throw std::invalid_argument("--threads must lie in 1..256");
  o.threads = a.threads;
  o.singular_curves = a.singular_curves;
  o.regions = a.regions;
  return o;
}

// The slice as the report states it.
Slice slice_of(const TraceOptions& opt, const CdprModel& model) {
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

// The robot with the slice's cable model (ideal cables when asked).
Robot traced_robot(const Robot& robot, const TraceOptions& opt) {
  Robot r = robot;
  if (opt.ideal)
    for (Cable& c : r.cables) c.ideal = true;
  return r;
}

}  // namespace catena::workspace
