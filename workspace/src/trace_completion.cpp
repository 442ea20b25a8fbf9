// III-C, completion: every end-point not yet used starts the arc of its other constraint.
#include "tracer_internal.hpp"

namespace catena::workspace::tracer6 {

void Tracer::completion() {
  for (std::size_t i = 0; i < rep_.end_points.size() && int(rep_.arcs.size()) < opt_.max_arcs; ++i) {
    EndPoint e = rep_.end_points[i];
    if (e.used_as_start) continue;
    rep_.end_points[i].used_as_start = true;
    for (int side = 0; side < 2; ++side) {
      const Leading& l = e.leading[side];
      const Leading& other = e.leading[1 - side];
      int c = -1, co = -1;
      for (int k = 0; k < int(cons_.size()); ++k) {
        if (cons_[k].lead.kind == l.kind && cons_[k].lead.cable == l.cable) c = k;
        if (cons_[k].lead.kind == other.kind && cons_[k].lead.cable == other.cable) co = k;
      }
      // Already an arc of this constraint through this end-point?
      bool have = false;
      for (int a : rep_.end_points[i].arcs)
        if (arc_constraint_.at(a) == c) have = true;
      if (have) continue;
      // Leave along the arc of c on the side where the other constraint is satisfied.
      std::array<double, Q + 1> z;
      std::copy(e.q.begin(), e.q.end(), z.begin());
      z[Q] = e.x;  // x free, y fixed
      const ArcFamily fam{&model_, {cons_[c].lim}, opt_.z};
      auto make = [&](double pp) { return fam.make(0, pp, z); };
      const auto dz = parameter_derivative(make, e.y, z);
      std::array<double, Q + 1> zp = z, zm = z;
      const double h = 1e-4;
      for (int k = 0; k < Q + 1; ++k) {
        zp[k] += h * dz(k);
        zm[k] -= h * dz(k);
      }
      const double slope = violation(co, zp.data()) - violation(co, zm.data());
      const double s = slope < 0 ? 1.0 : -1.0;  // direction of increasing y when s > 0
      P2 dir{s * dz(Q), s * 1.0};
      const double dn = std::hypot(dir[0], dir[1]);
      dir = {dir[0] / dn, dir[1] / dn};
      say("completion", "end-point " + std::to_string(e.id) + " starts the arc of " + to_string(l.kind) + " " + std::to_string(l.cable));
      trace_arc_from(e.branch, {c}, z, 0, e.y, "end-point " + std::to_string(e.id), false, dir, e.id);
      if (int(rep_.arcs.size()) >= opt_.max_arcs) {
        rep_.notes.push_back("completion stopped at max_arcs = " + std::to_string(opt_.max_arcs));
        break;
      }
    }
  }
}

}  // namespace catena::workspace::tracer6
