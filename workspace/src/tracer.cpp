#include "tracer_internal.hpp"

namespace catena::workspace {

namespace tracer6 {

Report Tracer::run() {
  const auto t_all = Clock::now();
  // ---- III-A: extremal poses ----
  auto t0 = Clock::now();
  const std::vector<Qv> sols = start_solutions();
  std::vector<int> branches;
  for (int k = 0; k < int(sols.size()); ++k) {
    bool inside = cables_pull(sols[k].data());
    for (int c = 0; c < int(cons_.size()); ++c)
      if (violation(c, sols[k].data()) > 0.0) inside = false;
    if (inside) branches.push_back(k);
  }
  rep_.counts["ik_solutions"] = long(sols.size());
  rep_.counts["branches"] = long(branches.size());
  if (branches.empty()) {
    std::ostringstream os;
    os << "start pose (" << opt_.start_x << ", " << opt_.start_y << ") is outside the workspace";
    if (sols.empty()) os << " (no IK solution found there)";
    else os << " (no IK solution there with every constraint within its bound and Fx > 0)";
    throw std::invalid_argument(os.str());
  }
  struct Task {
    int branch, axis;
    double sign;
  };
  std::vector<Task> tasks;
  for (int k : branches)
    for (int axis = 0; axis < 2; ++axis)
      for (double sign : {1.0, -1.0}) tasks.push_back({k, axis, sign});
  std::vector<std::vector<Extremal>> found(tasks.size());
  std::vector<std::vector<Seed>> found_seeds(tasks.size());
  for (std::size_t i = 0; i < tasks.size(); ++i)
    extremal_search(tasks[i].branch, sols[tasks[i].branch], tasks[i].axis, tasks[i].sign, found[i], found_seeds[i]);
  std::vector<Extremal> extremal;
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    extremal.insert(extremal.end(), found[i].begin(), found[i].end());
    seeds_.insert(seeds_.end(), found_seeds[i].begin(), found_seeds[i].end());
  }
  {
    std::string lead;
    for (const Extremal& e : extremal) lead += " " + e.dir + ":" + to_string(cons_[e.leading[0]].lead.kind) + std::to_string(cons_[e.leading[0]].lead.cable);
    say("extremal", std::to_string(extremal.size()) + " extremal poses:" + lead);
  }
  rep_.counts["extremal_poses"] = long(extremal.size());
  rep_.timings["extremal"] = seconds_since(t0);

  // ---- III-B: continuation from the extremal poses ----
  t0 = Clock::now();
  continue_from(extremal);
  rep_.counts["first_arcs"] = long(rep_.arcs.size());
  rep_.timings["continuation"] = seconds_since(t0);

  // ---- III-C: completion from the end-points ----
  t0 = Clock::now();
  completion();
  rep_.timings["completion"] = seconds_since(t0);
  const int border_arcs = int(rep_.arcs.size());

  // ---- III-D: crossings ----
  t0 = Clock::now();
  if (opt_.crossings) crossings(seeds_);
  rep_.timings["crossings"] = seconds_since(t0);

  // ---- singular curves ----
  t0 = Clock::now();
  if (opt_.singular_curves) {
    singular_curves(seeds_);
    solve_fold_ends();
  } else
    for (const Seed& s : seeds_) {
      SingularPoint sp{int(rep_.singular_points.size()), s.branch, s.x, s.y, std::vector<double>(s.q.begin(), s.q.end()), s.source, false};
      rep_.singular_points.push_back(sp);
    }
  rep_.timings["singular"] = seconds_since(t0);

  // ---- regions ----
  t0 = Clock::now();
  if (opt_.regions) regions();
  // After the regions, which seed from q +- a v with the continuation's v.
  normalise_kernels();
  record_fold_ends();
  rep_.timings["regions"] = seconds_since(t0);
  rep_.timings["total"] = seconds_since(t_all);

  rep_.counts["border_arcs"] = border_arcs;
  rep_.counts["singular_curves"] = long(rep_.arcs.size()) - border_arcs;
  rep_.counts["fold_ends"] = long(fold_ends_.size());
  rep_.counts["crossings"] = long(rep_.crossings.size());
  count_and_close();
  return rep_;
}

}  // namespace tracer6

Report trace(const Robot& robot, const TraceOptions& opt) {
  tracer6::Tracer t(robot, opt);
  return t.run();
}

}  // namespace catena::workspace
