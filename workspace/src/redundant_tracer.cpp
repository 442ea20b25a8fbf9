// The tracer of section IV (n > 6 cables): the border arcs with n - 5 leading cables from the
// extremal border points and the end-points, and the run of every stage.
#include <chrono>
#include <stdexcept>

#include "redundant_crossings.hpp"
#include "redundant_kkt.hpp"
#include "redundant_tracer.hpp"

namespace catena::workspace {

namespace redundant {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
}  // namespace

template <int n>
void RedundantTracer<n>::trace_arc_from(int branch, const std::vector<int>& lead, const Z& z0, int axis, double fixed,
                                        const std::string& start, bool both_ways, P2 dir, int from_end_point) {
  Arc arc;
  arc.id = int(rep_.arcs.size());
  arc.branch = branch;
  arc.kind = cons_[lead[0]].lead.kind;
  for (int c : lead) arc.leading.push_back(cons_[c].lead);
  arc.start = start;
  arc_leading_[arc.id] = lead;
  P2 p0;
  p0[axis] = z0[Q];
  p0[1 - axis] = fixed;
  const Vertex v0 =
      detail::make_vertex(p0[0], p0[1], z0.data(), Q, false, detail::residual_of(arc_system(lead, axis, fixed), z0));
  this->follow_both_ways(arc, v0, both_ways, from_end_point, [&](double sign, std::vector<Vertex>& out, int& end) {
    // Where no step could be taken: a singular point of the report.
    auto singular = [&](P2 at, const Z& u, int) {
      rep_.singular_points.push_back({int(rep_.singular_points.size()), branch, at[0], at[1],
                                      std::vector<double>(u.begin(), u.begin() + Q), "arc " + std::to_string(arc.id),
                                      false});
    };
    const detail::ArcFamily<n, K> fam{&model_, arc_limits(lead), opt_.z};
    return this->follow(fam, z0, axis, fixed, {sign * dir[0], sign * dir[1]}, arc.id, branch, lead,
                        detail::StepRule::balanced, out, end, singular);
  });
  say("continuation", "arc " + std::to_string(arc.id) + " (" + leading_name(lead) + "): " +
                          std::to_string(arc.vertices.size()) + " vertices, stops " + to_string(arc.stop_forward) + " / " +
                          to_string(arc.stop_backward));
  rep_.arcs.push_back(std::move(arc));
}

template <int n>
Report RedundantTracer<n>::run() {
  const auto t_all = Clock::now();
  auto t0 = Clock::now();
  const Qv q0 = start_solution();
  rep_.counts["ik_solutions"] = 1;
  rep_.counts["branches"] = 1;
  std::vector<Extremal> extremal;
  for (int axis = 0; axis < 2; ++axis)
    for (double sign : {1.0, -1.0}) extremal_search(q0, axis, sign, extremal);
  rep_.counts["extremal_poses"] = long(extremal.size());
  rep_.timings["extremal"] = seconds_since(t0);
  rep_.counts["kantorovich_tests_extremal"] = tests_;
  long tests_before = tests_;

  t0 = Clock::now();
  this->continue_from(extremal);
  rep_.counts["first_arcs"] = long(rep_.arcs.size());
  rep_.timings["continuation"] = seconds_since(t0);
  rep_.counts["kantorovich_tests_continuation"] = tests_ - tests_before;
  tests_before = tests_;

  t0 = Clock::now();
  completion();
  rep_.timings["completion"] = seconds_since(t0);
  rep_.counts["kantorovich_tests_completion"] = tests_ - tests_before;
  rep_.timings["singular"] = 0.0;

  t0 = Clock::now();
  split_by_kkt();
  rep_.timings["kkt_split"] = seconds_since(t0);
  // The border beyond the split points: pieces with fewer cables at T (redundant_kkt.hpp).
  t0 = Clock::now();
  if (opt_.ideal) {
    rep_.notes.push_back("ideal cables: no stationary pieces (the border of the ideal-cable LP is made of vertices with "
                         "n - 5 cables at a bound)");
  } else {
    detail::StationaryInput in;
    in.model = &model_;
    in.cons = &cons_;
    in.opt = &opt_;
    in.say = opt_.progress;
    detail::trace_stationary_pieces<n>(in, rep_, arc_leading_, kkt_);
  }
  rep_.timings["stationary"] = seconds_since(t0);
  // Every arc exists and has its final id: where two of them cross on different IK solutions
  // (the interior "criss-crossed by arcs"), certified (redundant_crossings.hpp).
  rep_.timings["crossings"] = 0.0;
  if (opt_.crossings) {
    detail::RedundantCrossingOptions co;
    co.z = opt_.z;
    co.certify = opt_.certified;
    co.progress = opt_.progress;
    detail::list_redundant_crossings(model_, cons_, co, rep_);
  }
  t0 = Clock::now();
  if (opt_.regions) classify();
  rep_.timings["regions"] = seconds_since(t0);
  rep_.timings["total"] = seconds_since(t_all);

  rep_.counts["border_arcs"] = long(rep_.arcs.size());
  rep_.counts["singular_curves"] = 0;
  if (!opt_.crossings) rep_.counts["crossings"] = 0;
  rep_.notes.push_back("n > 6: singular curves are not traced; singular points met are listed");
  this->count_and_close();
  return rep_;
}

}  // namespace redundant

namespace {

// Eigen spreads its larger products (the 48 x 48 Krawczyk tests of the stationary pieces, the
// 50 x 50 crossing tests) over every OpenMP thread by itself: the trace uses opt.threads, no more
// (a 1-thread COGIRO trace spent ~5 % of its samples in OpenMP spin-waits). Restored on return.
struct EigenThreads {
  int saved;
  explicit EigenThreads(int threads) : saved(Eigen::nbThreads()) { Eigen::setNbThreads(std::max(1, threads)); }
  ~EigenThreads() { Eigen::setNbThreads(saved); }
  EigenThreads(const EigenThreads&) = delete;
  EigenThreads& operator=(const EigenThreads&) = delete;
};

}  // namespace

Report trace_redundant(const Robot& robot, const TraceOptions& opt) {
  const EigenThreads eigen_threads(opt.threads);
  // 8 cables only: no 7-cable robot exists to test the tracer on, and verify handles 6 and 8.
  if (robot.n() != redundant::kCables)
    throw std::invalid_argument(robot.name + ": the tracer for more than 6 cables handles 8 cables, not " +
                                std::to_string(robot.n()));
  return redundant::RedundantTracer<redundant::kCables>(robot, opt).run();
}

}  // namespace catena::workspace
