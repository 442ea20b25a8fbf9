#include "catena/verify/certificate.hpp"

#include <algorithm>
#include <cmath>

#include "catena/interval/elementary.hpp"
#include "catena/interval/interval.hpp"
#include "whole.hpp"

namespace catena::verify {

namespace detail {

Whole::Whole(const workspace::Report& r, const Robot& rb, const CdprModel& m, const VerifyOptions& o,
             const std::vector<ItemResult>& items)
    : rep(r), robot(rb), model(m), opt(o) {
  for (const ItemResult& it : items) {
    if (it.kind == ItemKind::piece) piece[{it.arc, it.index}] = &it;
    else if (it.kind == ItemKind::vertex) vertex[{it.arc, it.index}] = &it;
    else if (it.kind == ItemKind::arc) arc[it.arc] = &it;
  }
}

double Whole::piece_bound(int id, int k) const {
  const auto it = piece.find({id, k});
  return it != piece.end() && it->second->certified ? it->second->hausdorff : -1.0;
}

const workspace::Arc* Whole::arc_by_id(int id) const {
  for (const workspace::Arc& a : rep.arcs)
    if (a.id == id) return &a;
  return nullptr;
}

const workspace::EndPoint* Whole::end_point_by_id(int id) const {
  for (const workspace::EndPoint& e : rep.end_points)
    if (e.id == id) return &e;
  return nullptr;
}

bool Whole::on_arc(const workspace::Arc& a, double x, double y) const {
  for (std::size_t k = 0; k < a.vertices.size(); ++k) {
    const workspace::Vertex& u = a.vertices[k];
    if (u.x == x && u.y == y) return true;
    if (k + 1 == a.vertices.size()) break;
    const double h = piece_bound(a.id, int(k));
    const workspace::Vertex& v = a.vertices[k + 1];
    if (h >= 0.0 && distance_to_segment(x, y, u.x, u.y, v.x, v.y) <= h + kSnap) return true;
  }
  return false;
}

// An upper bound, proven: the distance from p to one point a + t (b - a) of the segment, t in
// [0, 1] (the nearest in floating point), enclosed in outward-rounded intervals.
double distance_to_segment(double px, double py, double ax, double ay, double bx, double by) {
  const double dx = bx - ax, dy = by - ay, l2 = dx * dx + dy * dy;
  const double t = l2 > 0.0 ? std::clamp(((px - ax) * dx + (py - ay) * dy) / l2, 0.0, 1.0) : 0.0;
  const Interval T(t);
  const Interval ex = Interval(px) - (Interval(ax) + T * (Interval(bx) - Interval(ax)));
  const Interval ey = Interval(py) - (Interval(ay) + T * (Interval(by) - Interval(ay)));
  return sqrt(sqr(ex) + sqr(ey)).hi();
}

bool same_point(double x0, double y0, double x1, double y1) {
  return std::hypot(x0 - x1, y0 - y1) <= 1e-9 * (1.0 + std::fabs(x1) + std::fabs(y1));
}

}  // namespace detail

std::vector<ItemResult> verify_whole(const workspace::Report& report, const Robot& robot,
                                     const std::vector<ItemResult>& items, const VerifyOptions& options) {
  const CdprModel model = model_for_report(report, robot);
  const detail::Whole w(report, robot, model, options, items);
  std::vector<ItemResult> out;
  if (options.progress) options.progress("verify report", "topology, regions, branches");
  detail::check_topology(w, out);
  detail::check_regions(w, out);
  detail::check_branches(w, out);
  return out;
}

void append(VerificationResult& res, std::vector<ItemResult> items) {
  for (ItemResult& it : items) {
    auto& k = res.by_kind[it.kind];
    ++(it.certified ? res.certified : res.not_certified);
    ++(it.certified ? k.first : k.second);
    res.items.push_back(std::move(it));
  }
}

VerificationResult verify_certificate(const workspace::Report& report, const VerifyOptions& options) {
  const Robot robot = robot_for_report(report, options);
  VerifyOptions o = options;
  o.robot = &robot;
  VerificationResult res = verify_report(report, o);
  append(res, verify_whole(report, robot, res.items, o));
  return res;
}

}  // namespace catena::verify
