#include "catena/workspace/trace_request.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace catena::workspace {

namespace {
double finite(double v, const std::string& opt) {
  if (!std::isfinite(v)) throw std::invalid_argument(opt + " must be a finite number");
  return v;
}
}  // namespace

TraceOptions trace_options(const Robot& r, const TraceRequest& a) {
  if (r.n() < 6)
    throw std::invalid_argument(r.name + ": the tracer needs at least 6 cables, the robot has " + std::to_string(r.n()));
  TraceOptions o;
  o.z = a.z ? finite(*a.z, "--z") : r.slice.z;
  o.rpy = r.slice.rpy;
  o.T = a.T ? finite(*a.T, "--T") : r.tension_limit;
  if (!(o.T > 0.0)) throw std::invalid_argument("--T must be positive (got " + std::to_string(o.T) + ")");
  o.start_x = r.slice.start.x();
  o.start_y = r.slice.start.y();
  if (a.start) {
    o.start_x = finite((*a.start)[0], "--start x");
    o.start_y = finite((*a.start)[1], "--start y");
  }
  if (a.L_max) {
    o.L_max = finite(*a.L_max, "--lmax");
    if (!(o.L_max > 0.0)) throw std::invalid_argument("--lmax must be positive");
  }
  if (a.h_min) o.h_min = finite(*a.h_min, "--hmin");
  o.ideal = a.ideal;
  o.certified = a.certified;
  o.exact_tension = a.exact_tension;
  o.step = finite(a.step, "--step");
  if (!(o.step > 0.0) || o.step > 10.0) throw std::invalid_argument("--step must be in (0, 10] m");
  if (a.threads < 1) throw std::invalid_argument("--threads must be at least 1");
  o.threads = a.threads;
  o.singular_curves = a.singular_curves;
  o.regions = a.regions;
  return o;
}

}  // namespace catena::workspace
