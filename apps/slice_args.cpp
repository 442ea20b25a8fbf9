#include "slice_args.hpp"

#include <array>
#include <sstream>

#include "command.hpp"

namespace catena::app {

void add_slice_options(CLI::App& sub, SliceArgs& a) {
  sub.add_option("--z", a.z, "altitude of the slice [m] (default: the robot file's)");
  sub.add_option("--T", a.T, "tension limit [N] (default: the robot file's)");
  sub.add_option("--start", a.start, "start pose x,y [m] (default: the robot file's)");
  sub.add_option("--rpy", a.rpy, "platform orientation roll,pitch,yaw [deg] (default: the robot file's slice.rpy_deg)");
  sub.add_option("--lmax", a.lmax, "limit on the unstrained cable lengths [m] (default: the robot file's slice.L_max)");
  sub.add_option("--hmin", a.hmin, "lowest admissible cable altitude [m] (default: the robot file's slice.h_min)");
  sub.add_flag("--no-lmax", a.no_lmax, "no length limit, whatever the robot file says");
  sub.add_flag("--no-hmin", a.no_hmin, "no altitude limit, whatever the robot file says");
  sub.add_flag("--ideal", a.ideal, "ideal (massless, inextensible) cables");
  sub.add_flag("--exact-tension", a.exact, "bound the tension at the upper end A, not the paper's H_j");
}

workspace::TraceRequest slice_request(const SliceArgs& a) {
  workspace::TraceRequest q;
  q.z = a.z;
  q.T = a.T;
  if (!a.start.empty()) {
    std::istringstream is(a.start);
    double x, y;
    char comma;
    const bool parsed = bool(is >> x >> comma >> y) && comma == ',';
    if (!parsed || !(is >> std::ws).eof())
      throw InputError("--start must be x,y (got '" + a.start + "')");
    q.start = {x, y};
  }
  if (!a.rpy.empty()) {
    std::istringstream is(a.rpy);
    std::array<double, 3> v;
    char c1, c2;
    const bool parsed = bool(is >> v[0] >> c1 >> v[1] >> c2 >> v[2]) && c1 == ',' && c2 == ',';
    if (!parsed || !(is >> std::ws).eof())
      throw InputError("--rpy must be roll,pitch,yaw in degrees (got '" + a.rpy + "')");
    q.rpy_deg = v;
  }
  q.L_max = a.lmax;
  q.h_min = a.hmin;
  q.no_L_max = a.no_lmax;
  q.no_h_min = a.no_hmin;
  q.ideal = a.ideal;
  q.exact_tension = a.exact;
  return q;
}

}  // namespace catena::app
