// III-B, continuation: an arc followed with Kantorovich-certified steps from a point on it,
// its end-points (a second constraint at its bound), and whether a point lies on a traced arc.
#include "tracer_internal.hpp"

namespace catena::workspace::tracer6 {

void Tracer::trace_arc_from(int branch, const std::vector<int>& lead, const std::array<double, Q + 1>& z0, int axis,
                            double fixed, const std::string& start, bool both_ways, P2 dir, int from_end_point) {
  const int c = lead[0];
  const ArcFamily fam{&model_, {cons_[c].lim}, opt_.z};
  Arc arc;
  arc.id = int(rep_.arcs.size());
  arc.branch = branch;
  arc.kind = cons_[c].lead.kind;
  arc.leading = {cons_[c].lead};
  arc.start = start;
  arc_leading_[arc.id] = lead;
  P2 p0;
  p0[axis] = z0[Q];
  p0[1 - axis] = fixed;
  const Vertex v0 = make_vertex(p0[0], p0[1], z0.data(), Q, false, residual_of(fam.make(axis, fixed, z0), z0));
  follow_both_ways(arc, v0, both_ways, from_end_point, [&](double sign, std::vector<Vertex>& out, int& end) {
    // Where no step could be taken a singular curve may start: a seed.
    auto seed = [&](P2 at, const std::array<double, Q + 1>& u, int ax) {
      Qv q;
      std::copy(u.begin(), u.begin() + Q, q.begin());
      seeds_.push_back({branch, at[0], at[1], q, ax, "arc " + std::to_string(arc.id), 0.0});
    };
    return follow(fam, z0, axis, fixed, {sign * dir[0], sign * dir[1]}, arc.id, branch, lead,
                  detail::StepRule::doubling, out, end, seed);
  });
  say("continuation", "arc " + std::to_string(arc.id) + " " + to_string(arc.kind) + " " + std::to_string(cons_[c].lead.cable) +
                          " (branch " + std::to_string(branch) + "): " + std::to_string(arc.vertices.size()) +
                          " vertices, stops " + to_string(arc.stop_forward) + " / " + to_string(arc.stop_backward));
  rep_.arcs.push_back(std::move(arc));
}

}  // namespace catena::workspace::tracer6
