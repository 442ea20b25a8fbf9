// III-B, continuation: an arc followed with Kantorovich-certified steps from a point on it,
// its end-points (a second constraint at its bound), and whether a point lies on a traced arc.
#include "tracer_internal.hpp"

namespace catena::workspace::tracer6 {

template <class Fam>
Stop Tracer::follow(const Fam& fam, std::array<double, Fam::N> z, int axis, double p, P2 dir, int arc_id,
                    int branch, const std::set<int>& leading, std::vector<Vertex>& out, int& end_point,
                    std::vector<Seed>* seeds) {
  // What follow_curve asks of the tracer (follow.hpp).
  struct Host {
    Tracer& t;
    int branch, arc_id;
    const std::set<int>& leading;
    std::vector<Seed>* seeds;
    auto first_violated(const double* z_old, const double* z_new) const {
      return t.first_violated(z_old, z_new, leading);
    }
    int end_point(int c, const double* z, P2 at) const {
      return t.solve_end_point(branch, {*leading.begin(), c}, z, at[0], at[1], arc_id);
    }
    Vertex end_vertex(int e) const {
      const EndPoint& ep = t.rep_.end_points[e];
      return t.make_vertex(ep.x, ep.y, ep.q.data(), Q, false, 0.0);
    }
    void lost(P2 at, const std::array<double, Fam::N>& u, int ax) const {
      if (!seeds) return;
      Qv q;
      std::copy(u.begin(), u.begin() + Q, q.begin());
      seeds->push_back({branch, at[0], at[1], q, ax, "arc " + std::to_string(arc_id), 0.0});
    }
    bool admissible(const double* u) const { return t.fx_positive(u); }
    bool same_solution(const double* a, const double* b) const {
      return q_distance(std::vector<double>(a, a + Q), std::vector<double>(b, b + Q)) < 0.05;
    }
  } host{*this, branch, arc_id, leading, seeds};
  return detail::follow_curve(fam, z, axis, p, dir, opt_, detail::StepRule::doubling, sopt_, host, out, end_point,
                              tests_);
}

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
    return follow(fam, z0, axis, fixed, {sign * dir[0], sign * dir[1]}, arc.id, branch, {c}, out, end, &seeds_);
  });
  say("continuation", "arc " + std::to_string(arc.id) + " " + to_string(arc.kind) + " " + std::to_string(cons_[c].lead.cable) +
                          " (branch " + std::to_string(branch) + "): " + std::to_string(arc.vertices.size()) +
                          " vertices, stops " + to_string(arc.stop_forward) + " / " + to_string(arc.stop_backward));
  rep_.arcs.push_back(std::move(arc));
}

// The two families follow() is used with (continuation of arcs here, singular curves in
// trace_singular.cpp).
template Stop Tracer::follow<ArcFamily>(const ArcFamily&, std::array<double, ArcFamily::N>, int, double, P2,
                                               int, int, const std::set<int>&, std::vector<Vertex>&, int&,
                                               std::vector<Seed>*);
template Stop Tracer::follow<SingularFamily>(const SingularFamily&, std::array<double, SingularFamily::N>, int,
                                                    double, P2, int, int, const std::set<int>&,
                                                    std::vector<Vertex>&, int&, std::vector<Seed>*);

}  // namespace catena::workspace::tracer6
