// The border is closed, and each arc is one pass along its curve.
#include <algorithm>
#include <cctype>
#include <cmath>

#include "whole.hpp"

namespace catena::verify::detail {

namespace {

bool has(const std::vector<int>& v, int x) { return std::find(v.begin(), v.end(), x) != v.end(); }

bool holds_constraints(const workspace::EndPoint& e, const workspace::Arc& a) {
  for (const workspace::Leading& l : a.leading) {
    bool found = false;
    for (const workspace::Leading& m : e.leading) found = found || (m.kind == l.kind && m.cable == l.cable);
    if (!found) return false;
  }
  return true;
}

bool is_fold_end(const workspace::EndPoint& e) {
  return !e.leading.empty() && e.leading[0].kind == workspace::ConstraintKind::singular;
}

// The arc named in a piece's `start` ("split of arc 12 (...)", "multiplier of arc 3 (cable 2)",
// "cable 4 at T of arc 7"), or -1.
int origin_arc(const std::string& start) {
  const std::string key = "of arc ";
  const std::size_t p = start.find(key);
  if (p == std::string::npos) return -1;
  int id = 0, digits = 0;
  for (std::size_t k = p + key.size(); k < start.size() && std::isdigit(static_cast<unsigned char>(start[k])); ++k, ++digits)
    id = id * 10 + (start[k] - '0');
  return digits > 0 && digits < 9 ? id : -1;
}

// Why one end of arc `a` is not a closed end of the border ("" when it is). `last`: the forward
// end (its last vertex), else the backward end (its first vertex).
std::string open_end(const Whole& w, const workspace::Arc& a, bool last) {
  const workspace::Vertex& v = last ? a.vertices.back() : a.vertices.front();
  using workspace::StopKind;
  const workspace::Stop& stop = last ? a.stop_forward : a.stop_backward;
  const std::string named = "(stop '" + workspace::to_string(stop) + "')";
  const bool singular = a.kind == workspace::ConstraintKind::singular;
  // At one of its end-points (for a singular curve: a fold end, where it stops at a bound).
  if (stop.kind == StopKind::end_point || stop.kind == StopKind::start || (singular && stop.kind == StopKind::bound)) {
    for (int id : a.end_points) {
      const workspace::EndPoint* e = w.end_point_by_id(id);
      if (!e || !same_point(e->x, e->y, v.x, v.y)) continue;
      if (!has(e->arcs, a.id)) return "end-point " + std::to_string(id) + " at its end does not name it";
      if (singular != is_fold_end(*e))
        return "end-point " + std::to_string(id) + (singular ? " is not a fold end" : " is a fold end, the arc is no singular curve");
      if (!singular && !holds_constraints(*e, a))
        return "end-point " + std::to_string(id) + " does not hold the arc's leading constraints";
      return "";
    }
    return "no end-point of the arc lies at this end " + named;
  }
  // Links to the next piece of the same border (n > 6): the piece that starts here names this arc.
  const bool linked = stop.kind == StopKind::split || stop.kind == StopKind::multiplier || stop.kind == StopKind::cable_at_T;
  if (last && linked && !stop.untraced) {
    for (const workspace::Arc& b : w.rep.arcs)
      if (b.id != a.id && !b.vertices.empty() && origin_arc(b.start) == a.id &&
          b.vertices.front().x == v.x && b.vertices.front().y == v.y)
        return "";
    if (stop.arc >= 0)  // "cable j at T, split of arc N": it meets arc N here
      if (const workspace::Arc* b = w.arc_by_id(stop.arc); b && w.on_arc(*b, v.x, v.y)) return "";
    return "no piece continues the border from this end " + named;
  }
  if (!last && linked) {
    const int from = origin_arc(a.start);
    if (const workspace::Arc* b = from >= 0 ? w.arc_by_id(from) : nullptr; b && w.on_arc(*b, v.x, v.y)) return "";
    return "the piece it starts from ('" + a.start + "') does not pass through its first vertex";
  }
  return "the border is open there " + named;
}

// Consecutive pieces that are graphs over the same coordinate (the tubes' parameter: the one along
// which the chord is longer) must advance in it the same way: the opposite way, the second retraces
// the first (the tubes prove one curve through their shared vertex), the vertices are out of order.
std::string order_problem(const workspace::Arc& a) {
  const auto& v = a.vertices;
  for (std::size_t k = 1; k + 1 < v.size(); ++k) {
    const double dx0 = v[k].x - v[k - 1].x, dy0 = v[k].y - v[k - 1].y;
    const double dx1 = v[k + 1].x - v[k].x, dy1 = v[k + 1].y - v[k].y;
    // A turn of more than 90 degrees between two chords: the tracer's steps turn by at most 35
    // degrees on the shipped robots' reports (cos >= 0.83); a vertex moved out of order along the
    // curve makes its pieces run back. A check, not a proof of order (docs/report.md).
    if (dx0 * dx1 + dy0 * dy1 < 0.0)
      return "pieces " + std::to_string(k - 1) + " and " + std::to_string(k) + " turn back by more than 90 degrees at vertex " +
             std::to_string(k) + ": the vertices are out of order along the curve";
    const bool x0 = std::fabs(dx0) >= std::fabs(dy0), x1 = std::fabs(dx1) >= std::fabs(dy1);
    if (x0 != x1) continue;
    const double d0 = x0 ? dx0 : dy0, d1 = x1 ? dx1 : dy1;
    if (d0 * d1 < 0.0)
      return "pieces " + std::to_string(k - 1) + " and " + std::to_string(k) + " run in opposite " + (x0 ? "x" : "y") +
             " directions at vertex " + std::to_string(k) + ": the vertices are out of order along the curve";
    if (d0 == 0.0 || d1 == 0.0) return "vertex " + std::to_string(d0 == 0.0 ? k : k + 1) + " repeats the one before it";
  }
  return "";
}

}  // namespace

void check_topology(const Whole& w, std::vector<ItemResult>& out) {
  for (const workspace::Arc& a : w.rep.arcs) {
    ItemResult it;
    it.kind = ItemKind::topology;
    it.arc = a.id;
    it.index = a.id;
    std::string why;
    if (a.vertices.size() < 2) {
      why = "the arc has fewer than two vertices";
    } else {
      it.x = a.vertices.front().x;
      it.y = a.vertices.front().y;
      const workspace::Vertex &f = a.vertices.front(), &l = a.vertices.back();
      const bool fwd = a.stop_forward.kind == workspace::StopKind::closed, bwd = a.stop_backward.kind == workspace::StopKind::closed;
      if (a.closed || fwd || bwd) {
        if (!(a.closed && fwd && bwd))
          why = "'closed' and the stops disagree";
        else if (!(f.x == l.x && f.y == l.y))
          why = "a closed arc whose last vertex is not its first";
      } else {
        const std::string b = open_end(w, a, false), e = open_end(w, a, true);
        if (!b.empty()) why = "backward end (vertex 0): " + b;
        else if (!e.empty()) why = "forward end (vertex " + std::to_string(a.vertices.size() - 1) + "): " + e;
      }
      if (why.empty()) why = order_problem(a);
    }
    it.certified = why.empty();
    if (!it.certified) it.reason = "topology: arc " + std::to_string(a.id) + ": " + why;
    out.push_back(std::move(it));
  }
  // Each end-point joins the arcs it names, at one of their ends.
  for (const workspace::EndPoint& e : w.rep.end_points) {
    ItemResult it;
    it.kind = ItemKind::topology;
    it.index = e.id;
    it.x = e.x;
    it.y = e.y;
    std::string why;
    const std::size_t want = is_fold_end(e) ? 1 : 2;
    if (e.arcs.size() < want)
      why = "it names " + std::to_string(e.arcs.size()) + " arc(s): the arc of its other constraint was not traced";
    for (int id : e.arcs) {
      if (!why.empty()) break;
      const workspace::Arc* a = w.arc_by_id(id);
      if (!a) {
        why = "it names arc " + std::to_string(id) + ", which the report does not have";
      } else if (a->vertices.empty() ||
                 !(same_point(e.x, e.y, a->vertices.front().x, a->vertices.front().y) ||
                   same_point(e.x, e.y, a->vertices.back().x, a->vertices.back().y))) {
        why = "arc " + std::to_string(id) + " does not end at it";
      } else if (!has(a->end_points, e.id)) {
        why = "arc " + std::to_string(id) + " does not list it";
      }
    }
    it.certified = why.empty();
    if (!it.certified) it.reason = "topology: end-point " + std::to_string(e.id) + ": " + why;
    out.push_back(std::move(it));
  }
}

}  // namespace catena::verify::detail
