#include "slice_args.hpp"

#include <array>
#include <sstream>

#include "command.hpp"

namespace catena::app {

void add_slice_options(Options& sub, SliceArgs& a) {
  sub.option("--z", a.z, "altitude of the slice [m] (default: the robot file's)");
  sub.option("--T", a.T, "tension limit [N] (default: the robot file's)");
  sub.option("--start", a.start, "start pose x,y [m] (default: the robot file's)");
  sub.option("--rpy", a.rpy, "platform orientation roll,pitch,yaw [deg] (default: the robot file's slice.rpy_deg)");
  sub.option("--lmax", a.lmax, "limit on the unstrained cable lengths [m] (default: the robot file's slice.L_max)");
  sub.option("--hmin", a.hmin, "lowest admissible cable altitude [m] (default: the robot file's slice.h_min)");
  sub.flag("--no-lmax", a.no_lmax, "no length limit, whatever the robot file says");
  sub.flag("--no-hmin", a.no_hmin, "no altitude limit, whatever the robot file says");
  sub.flag("--ideal", a.ideal, "ideal (massless, inextensible) cables");
  sub.flag("--exact-tension", a.exact, "bound the tension at the upper end A, not the paper's H_j");
}

template <std::size_t K>
std::array<double, K> parse_numbers(const std::string& text, const std::string& option, const std::string& form) {
  std::istringstream is(text);
  std::array<double, K> v;
  bool parsed = true;
  for (std::size_t k = 0; k < K && parsed; ++k) {
    char comma = ',';
    parsed = bool(is >> v[k]) && (k + 1 == K || (is >> comma && comma == ','));
  }
  if (!parsed || !(is >> std::ws).eof()) throw InputError(option + " must be " + form + " (got '" + text + "')");
  return v;
}
template std::array<double, 2> parse_numbers<2>(const std::string&, const std::string&, const std::string&);
template std::array<double, 3> parse_numbers<3>(const std::string&, const std::string&, const std::string&);
template std::array<double, 4> parse_numbers<4>(const std::string&, const std::string&, const std::string&);

workspace::TraceRequest slice_request(const SliceArgs& a) {
  workspace::TraceRequest q;
  q.z = a.z;
  q.T = a.T;
  if (!a.start.empty()) q.start = parse_numbers<2>(a.start, "--start", "x,y");
  if (!a.rpy.empty()) q.rpy_deg = parse_numbers<3>(a.rpy, "--rpy", "roll,pitch,yaw in degrees");
  q.L_max = a.lmax;
  q.h_min = a.hmin;
  q.no_L_max = a.no_lmax;
  q.no_h_min = a.no_hmin;
  q.ideal = a.ideal;
  q.exact_tension = a.exact;
  return q;
}

}  // namespace catena::app
