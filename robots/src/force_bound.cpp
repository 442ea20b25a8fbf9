// The outside-cell certificate (force_bound.hpp): the support of each cable's force sector.
#include "catena/robots/force_bound.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <limits>

namespace catena {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Upper bound of max {a Fx + b Fz : Fx >= 0, Fz >= -s Fx, Fx^2 + Fz^2 <= 1} over a, b, s in the
// given intervals (force_bound.hpp): the arc's two ends, its inside when (a, b) may point into it,
// and the origin.
double sector_support(const Interval& a, const Interval& b, const Interval& s) {
  // Empty enclosures come from divisions by [0, 0] (a vertical cable, d = 0): nothing is known.
  if (a.is_empty() || b.is_empty() || s.is_empty()) return kInf;
  double best = std::max(0.0, b.hi());
  best = std::max(best, ((a - s * b) / sqrt(1.0 + sqr(s))).hi());
  if (a.hi() >= 0.0 && (b + s * a).hi() >= 0.0) best = std::max(best, sqrt(sqr(a) + sqr(b)).hi());
  return best != best ? kInf : best;  // NaN: nothing known
}

}  // namespace

Interval force_radius(const CdprModel& model, int i, const Interval& h, double T, bool tension_at_A) {
  if (!tension_at_A || h.hi() < 0.0) return Interval(T);
  return Interval(T) + model.cable[i].w * Interval(0.0, std::max(0.0, h.hi()));
}

double equilibrium_bound(const CdprModel& model, const Interval& x, const Interval& y, double z, double T,
                         bool tension_at_A, const std::array<double, 6>& dir) {
  const Interval inv_mg = 1.0 / (Interval(model.mass) * model.g);
  const Interval yf[3] = {dir[0], dir[1], dir[2]}, ym[3] = {dir[3], dir[4], dir[5]};
  Interval total = (yf[0] * model.f_ext.x() + yf[1] * model.f_ext.y() + yf[2] * model.f_ext.z() +
                    ym[0] * model.m_ext.x() + ym[1] * model.m_ext.y() + ym[2] * model.m_ext.z()) *
                   inv_mg;
  for (int i = 0; i < model.n(); ++i) {
    const CableGeometry<Interval> gm = model.geometry<Interval>(i, x, y, Interval(z));
    const Eigen::Vector3d& r = model.r[i];
    // g = dir_f + dir_m x r: dir . (F, r x F) = F . g.
    const Interval gx = yf[0] + (ym[1] * r.z() - ym[2] * r.y());
    const Interval gy = yf[1] + (ym[2] * r.x() - ym[0] * r.z());
    const Interval gz = yf[2] + (ym[0] * r.y() - ym[1] * r.x());
    const Interval a = -(gx * gm.ux + gy * gm.uy) * inv_mg;
    const Interval b = -gz * inv_mg;
    const Interval s = -gm.h / gm.d;
    const double sup = sector_support(a, b, s);
    if (sup == kInf) return kInf;
    total = total + force_radius(model, i, gm.h, T, tension_at_A) * Interval(0.0, sup);
  }
  const double hi = total.hi();
  return hi != hi ? kInf : hi;
}

bool cable_cannot_reach(const CdprModel& model, int i, const Interval& x, const Interval& y, double z, double T,
                        double L_max) {
  const CableGeometry<Interval> gm = model.geometry<Interval>(i, x, y, Interval(z));
  const Interval chord = sqrt(sqr(gm.d) + sqr(gm.h));
  const CdprModel::CableData& c = model.cable[i];
  const Interval L(L_max);
  const Interval reach = c.ideal ? L : L * (1.0 + sqrt(sqr(Interval(T)) + sqr(T + c.w * L)) / c.EA0);
  return chord.lo() > reach.hi();
}

std::array<double, 4> equilibrium_window(const CdprModel& model) {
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
  w[0] = std::nextafter(w[0], -inf);
  w[2] = std::nextafter(w[2], -inf);
  w[1] = std::nextafter(w[1], inf);
  w[3] = std::nextafter(w[3], inf);
  return w;
}

}  // namespace catena
