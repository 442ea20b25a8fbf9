// The derived window (pave.hpp): the bounding box of the points A_i - r_i.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "catena/pave/pave.hpp"

namespace catena::pave {

// Horizontal equilibrium: sum_i Fx_i u_i = f_ext,xy with u_i the horizontal unit vector from A_i
// to B_i = C + r_i and Fx_i > 0. With f_ext,xy = 0 this says 0 = sum_i lambda_i ((A_i - r_i) - C)_xy
// with lambda_i = Fx_i / d_i > 0, so C_xy is a convex combination of the (A_i - r_i)_xy. A cable
// with d_i = 0 hangs vertically and pulls no horizontal force; it drops out of the sum and C is
// then A_i - r_i itself, also in the hull. z plays no part.
std::array<double, 4> derived_window(const CdprModel& model, double /*z*/) {
  if (model.f_ext.x() != 0.0 || model.f_ext.y() != 0.0)
    throw std::invalid_argument("the external force has a horizontal part: give the window (--window)");
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::array<double, 4> w{inf, -inf, inf, -inf};
  for (int i = 0; i < model.n(); ++i) {
    const double px = model.A[i].x() - model.r[i].x(), py = model.A[i].y() - model.r[i].y();
    w[0] = std::min(w[0], px);
    w[1] = std::max(w[1], px);
    w[2] = std::min(w[2], py);
    w[3] = std::max(w[3], py);
  }
  // px, py are rounded differences: widen by one ulp each way so the box holds the exact hull.
  w[0] = std::nextafter(w[0], -inf);
  w[2] = std::nextafter(w[2], -inf);
  w[1] = std::nextafter(w[1], inf);
  w[3] = std::nextafter(w[3], inf);
  return w;
}

}  // namespace catena::pave
