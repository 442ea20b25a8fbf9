// The branches: a report of 6 sagging cables is traced from every IK solution at the start pose,
// one branch per solution of the certified enumeration (robots/ik_enumeration.hpp, L0 <= the
// slice's L_max or 100 m, as the tracer enumerates). verify enumerates again and requires as many
// branches as solutions, none undecided, and every item on one of them. Which start solution an
// arc descends from is not checked (the continuation from the start is not re-traced).
// Ideal cables have one IK solution (the tensions solve a linear system), as has the min-max
// solution of n > 6 cables that the redundant tracer starts from: branch 0 only.
#include <algorithm>

#include "catena/report/slice_constraints.hpp"
#include "catena/robots/ik_enumeration.hpp"
#include "whole.hpp"

namespace catena::verify::detail {

void check_branches(const Whole& w, std::vector<ItemResult>& out) {
  const workspace::Report& r = w.rep;
  ItemResult it;
  it.kind = ItemKind::branches;
  it.x = r.slice.start_x;
  it.y = r.slice.start_y;
  std::string why;
  int count = 1;
  std::string how = "one IK solution at the start pose";
  if (r.cables == 6 && r.slice.model == workspace::CableModel::sagging) {
    IkEnumerationOptions eo;
    eo.L_max = workspace::length_bound(r.slice);
    eo.threads = std::max(1, w.opt.threads);
    const IkEnumeration en = enumerate_ik(w.model, {r.slice.start_x, r.slice.start_y, r.slice.z}, r.slice.T, eo);
    count = int(en.solutions.size());
    how = std::to_string(count) + " certified IK solution(s) at the start pose (L0 <= " + std::to_string(eo.L_max) + " m)";
    if (!en.undecided.empty() || en.stats.truncated)
      why = std::to_string(en.undecided.size()) + " IK box(es) at the start pose undecided" +
            (en.stats.truncated ? " and the enumeration truncated" : "") + ": branches may be missing";
    for (const char* key : {"ik_certified", "ik_solutions"}) {
      const auto c = r.counts.find(key);
      if (why.empty() && c != r.counts.end() && c->second != count)
        why = std::string("the report's counts.") + key + " is " + std::to_string(c->second) +
              ", the enumeration finds " + std::to_string(count) + " certified solution(s)";
    }
  }
  const auto in_range = [&](int b, const std::string& what) {
    if (why.empty() && (b < 0 || b >= count))
      why = what + " is on branch " + std::to_string(b) + ", but there are " + how;
  };
  for (const workspace::Arc& a : r.arcs) in_range(a.branch, "arc " + std::to_string(a.id));
  for (const workspace::EndPoint& e : r.end_points) in_range(e.branch, "end-point " + std::to_string(e.id));
  for (const workspace::SingularPoint& s : r.singular_points) in_range(s.branch, "singular point " + std::to_string(s.id));
  for (const workspace::Crossing& c : r.crossings)
    for (int b : c.branches) in_range(b, "crossing " + std::to_string(c.id));
  it.certified = why.empty();
  if (it.certified)
    it.note = how;
  else
    it.reason = "branches: " + why;
  out.push_back(std::move(it));
}

}  // namespace catena::verify::detail
