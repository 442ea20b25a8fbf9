// The verification of each kind of item, templated on the interval scalar I. Included by
// verify_interval.cpp (I = Interval) and verify_mpfr.cpp (I = MpfrInterval).
#pragma once

#include <omp.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <functional>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "catena/interval/mpfr_interval.hpp"
#include "catena/report/slice_constraints.hpp"
#include "catena/robots/redundant.hpp"
#include "catena/robots/systems.hpp"
#include "catena/solvers/newton.hpp"
#include "catena/verify/box_test.hpp"
#include "catena/verify/families.hpp"
#include "catena/verify/mpfr_support.hpp"
#include "catena/verify/verify.hpp"

namespace catena::verify::detail {

// Two Limits are the same constraint when kind, cable and bound agree: in an ideal B-tension
// slice, "tension" (H_j = T^2) and "slack" (H_j = (1 N)^2) are both LimitKind::tension_b.
inline bool same_limit(const Limit& a, const Limit& b) {
  return a.kind == b.kind && a.cable == b.cable && a.value == b.value;
}

using workspace::SliceConstraint;

struct Context {
  const workspace::Report* report = nullptr;
  CdprModel model;
  double z = 0.0;
  std::vector<SliceConstraint> constraints;  // every constraint of the slice
  VerifyOptions opt;
  RootTestMethod method = RootTestMethod::Krawczyk;
  int mpfr_bits = 0;  // 0: double intervals

  // The model's Limit of a report's constraint; nullopt for "singular" or unknown cables.
  std::optional<Limit> limit_of(const workspace::Leading& l) const {
    if (l.cable < 1 || l.cable > model.n()) return std::nullopt;
    for (const SliceConstraint& c : constraints)
      if (c.lim.cable == l.cable - 1 && c.lead.kind == l.kind) return c.lim;
    return std::nullopt;
  }
  const SliceConstraint* find(const Limit& l) const {
    for (const SliceConstraint& c : constraints)
      if (same_limit(c.lim, l)) return &c;
    return nullptr;
  }
  // limit_residual * inside_sign > 0 strictly inside.
  double inside_sign(const Limit& l) const {
    if (const SliceConstraint* c = find(l)) return -c->sign;
    return l.kind == LimitKind::altitude ? 1.0 : -1.0;
  }
  bool is_slack(const Limit& l) const {
    const SliceConstraint* c = find(l);
    return c && c->lead.kind == workspace::ConstraintKind::slack;
  }
  std::string name_of(const Limit& l) const {
    const std::string j = std::to_string(l.cable + 1);
    if (is_slack(l)) return "H_" + j + " > (" + fmt(l.value) + " N)^2 (slack)";
    switch (l.kind) {
      case LimitKind::tension_b: return "H_" + j + " < T^2";
      case LimitKind::tension_a: return "T_A" + j + "^2 < T^2";
      case LimitKind::length: return "L0_" + j + " < L_max";
      case LimitKind::altitude: return "lowest point of cable " + j + " > h";
    }
    return "?";
  }
  double tol(double v) const { return opt.tolerance * std::fabs(v) + opt.absolute; }

 private:
  static std::string fmt(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%g", v);
    return b;
  }
};

// Double bounds of both scalars, rounded outward.
inline double lo_of(const Interval& x) { return x.lo(); }
inline double hi_of(const Interval& x) { return x.hi(); }
inline double lo_of(const MpfrInterval& x) { return x.lo_down(); }
inline double hi_of(const MpfrInterval& x) { return x.hi_up(); }

// A certified report states for each piece a bound on the distance between its segment and the
// true curve (Vertex::hausdorff of its first vertex); the piece is certified only when its proven
// bound h is within it. Empty when it is.
inline std::string stated_hausdorff_refusal(const workspace::Report& rep, const workspace::Vertex& first, double h,
                                            const VerifyOptions& opt) {
  if (first.hausdorff > 0.0) {
    if (h <= first.hausdorff) return {};
    std::ostringstream os;
    os << "hausdorff: bound " << h << " m exceeds the " << first.hausdorff << " m the report states";
    return os.str();
  }
  if (!rep.slice.certified || opt.state_hausdorff) return {};
  return "hausdorff: the report states no bound for the piece";
}

inline ItemResult make_item(ItemKind kind, int arc, int index) {
  ItemResult it;
  it.kind = kind;
  it.arc = arc;
  it.index = index;
  return it;
}

// "" when every side condition holds strictly over the box q (3n intervals); else the reason.
// `skip` are the item's leading constraints; `monotone`, when set, may prove one failing
// constraint instead (the arc piece at an end-point).
template <class I>
std::string side_conditions(const Context& ctx, const I* q, const std::vector<Limit>& skip,
                            const std::function<bool(const Limit&)>& monotone = {}) {
  for (int i = 0; i < ctx.model.n(); ++i) {
    const I& Fx = q[3 * i];
    if (!(lo_of(Fx) > 0.0))
      return hi_of(Fx) <= 0.0
                 ? "side condition violated: Fx_" + std::to_string(i + 1) + " <= 0"
                 : "side condition undecided: Fx_" + std::to_string(i + 1) + " > 0";
  }
  for (const SliceConstraint& sc : ctx.constraints) {
    const Limit& c = sc.lim;
    bool skipped = false;
    for (const Limit& s : skip) skipped = skipped || same_limit(s, c);
    if (skipped) continue;
    const I r = ctx.model.limit_residual(c, q) * I(-sc.sign);  // > 0 inside
    if (lo_of(r) > 0.0) continue;
    if (monotone && monotone(c)) continue;
    return (hi_of(r) < 0.0 ? "side condition violated: " : "side condition undecided: ") + ctx.name_of(c);
  }
  return "";
}


// The tangent's larger component: true when it is x (then x is the coordinate to fix).
template <class Fam>
bool tangent_along_x(const Fam& fam, const std::array<double, Fam::N>& w) {
  constexpr int N = Fam::N, M = Fam::M;
  Eigen::Matrix<double, M, 1> f;
  Eigen::Matrix<double, M, N> J;
  evaluate_with_jacobian(fam, w, f, J);
  Eigen::Matrix<double, M, M> A;  // columns without y
  for (int k = 0, j = 0; k < N; ++k)
    if (k != Fam::Y) A.col(j++) = J.col(k);
  const Eigen::Matrix<double, M, 1> t = Eigen::PartialPivLU<Eigen::Matrix<double, M, M>>(A).solve(-J.col(Fam::Y));
  const double dxdy = t(Fam::X);  // X is the last but one column of A: index Fam::X
  return !std::isfinite(dxdy) || std::fabs(dxdy) > 1.0;
}

// A point item's result in the family's full layout, with the enclosure of its solution.
template <class I, int NU>
struct PointBox {
  bool certified = false;
  std::string reason;
  Box<I, NU> box{};
  double radius = 0.0, radius_q = 0.0;
  double tolerance = 0.0;  // the relative box radius at which it was proven
};

// The box around each reported number: `tolerance` relative to its magnitude, but to at least 1
// (newton, metre). A number that passes near zero along an arc (a vertical force of a millinewton
// on a nearly slack cable) would otherwise get a box of 1e-12, narrower than the rounding of the
// other reported numbers propagates to it, and a correct vertex would be refused.
template <int N>
std::array<double, N> radii(const Context& ctx, const std::array<double, N>& c, double tolerance) {
  std::array<double, N> R;
  for (int k = 0; k < N; ++k) R[k] = tolerance * std::max(std::fabs(c[k]), 1.0) + ctx.opt.absolute;
  return R;
}

// The relative box radii a point item is tried at: the tolerance, then ten times larger up to
// max_tolerance (a reported value rounded a little coarser than the tolerance, e.g. a crossing
// refined less tightly than the tracer's vertices, is still proven; the radius used is reported).
inline std::vector<double> tolerances(const Context& ctx) {
  std::vector<double> t{ctx.opt.tolerance};
  while (t.size() < 8 && t.back() * 10.0 <= ctx.opt.max_tolerance * (1.0 + 1e-9)) t.push_back(t.back() * 10.0);
  return t;
}

inline std::string reason_of(Outcome o) {
  switch (o) {
    case Outcome::singular: return std::string("singular: ") + to_string(o);
    case Outcome::no_solution:
      return "no unique solution: no solution within the tolerance box of the reported values";
    default: return std::string("no unique solution: ") + to_string(o);
  }
}

// Certify the square system `sys` whose unknowns are the family layout with index P removed
// (P < 0: nothing removed), at reported values w (family layout).
template <class I, int NU, class Sys>
PointBox<I, NU> certify_point(const Context& ctx, const Sys& sys, const std::array<double, NU>& w, int P,
                              int q_count) {
  PointBox<I, NU> out;
  std::array<double, Sys::N> c;
  for (int k = 0, j = 0; k < NU; ++k)
    if (k != P) c[j++] = w[k];
  PointResult<I, Sys::N> pr;
  for (double t : tolerances(ctx)) {
    pr = point_test<I>(sys, c, radii<Sys::N>(ctx, c, t), ctx.method);
    if (pr.outcome == Outcome::certified) {
      out.tolerance = t;
      break;
    }
    if (out.reason.empty()) out.reason = reason_of(pr.outcome);  // at the tolerance asked for
  }
  if (pr.outcome != Outcome::certified) {
    if (ctx.opt.max_tolerance > ctx.opt.tolerance) {
      char b[64];
      std::snprintf(b, sizeof b, " (also at box radii up to %g)", tolerances(ctx).back());
      out.reason += b;
    }
    return out;
  }
  out.reason.clear();
  for (int k = 0, j = 0; k < NU; ++k) {
    if (k == P) {
      out.box[k] = I(w[k]);
      continue;
    }
    out.box[k] = pr.enclosure[j];
    const double r = pr.radius[j];
    if (k >= NU - 2)
      out.radius = std::max(out.radius, r);
    else if (k < q_count)
      out.radius_q = std::max(out.radius_q, r / std::max(1.0, std::fabs(w[k])));
    ++j;
  }
  out.certified = true;
  return out;
}

template <std::size_t NU>
bool finite_all(const std::array<double, NU>& w) {
  for (double v : w)
    if (!std::isfinite(v)) return false;
  return true;
}

}  // namespace catena::verify::detail
