// undecided_reach (pave/undecided_reach.hpp) against brute force: points sampled in the undecided
// cells and along the arcs' segments.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "catena/pave/undecided_reach.hpp"

namespace {

using catena::workspace::Arc;
using catena::workspace::Cell;
using catena::workspace::CellKind;
using catena::workspace::Paving;

// A 2 x 2 m window in 0.1 m cells, a third of them undecided; two arcs, one of them a closed loop.
struct Case {
  Paving paving;
  std::vector<Arc> arcs;
  Case() {
    std::mt19937 rng(7);
    for (int i = 0; i < 20; ++i)
      for (int j = 0; j < 20; ++j) {
        Cell c;
        c.x0 = 0.1 * i, c.x1 = 0.1 * (i + 1), c.y0 = 0.1 * j, c.y1 = 0.1 * (j + 1);
        c.kind = rng() % 3 == 0 ? CellKind::undecided : CellKind::outside;
        paving.cells.push_back(c);
      }
    Arc loop, line;
    for (int k = 0; k <= 40; ++k) {
      const double t = 2.0 * M_PI * k / 40;
      catena::workspace::Vertex v;
      v.x = 1.0 + 0.5 * std::cos(t), v.y = 1.0 + 0.4 * std::sin(t);
      loop.vertices.push_back(v);
    }
    for (double x : {0.2, 0.9, 1.7}) {
      catena::workspace::Vertex v;
      v.x = x, v.y = 0.15 + 0.3 * x;
      line.vertices.push_back(v);
    }
    arcs = {loop, line};
  }
};

// The distance from (x, y) to the arcs, by points every 0.2 mm along their segments.
double sampled_distance(const std::vector<Arc>& arcs, double x, double y) {
  double d = std::numeric_limits<double>::infinity();
  for (const Arc& a : arcs)
    for (std::size_t k = 0; k + 1 < a.vertices.size(); ++k) {
      const auto &p = a.vertices[k], &q = a.vertices[k + 1];
      const int n = 1 + int(std::hypot(q.x - p.x, q.y - p.y) / 2e-4);
      for (int s = 0; s <= n; ++s) {
        const double t = double(s) / n;
        d = std::min(d, std::hypot(x - (p.x + t * (q.x - p.x)), y - (p.y + t * (q.y - p.y))));
      }
    }
  return d;
}

TEST(UndecidedReach, BoundsEverySampledPointAndIsNotLoose) {
  const Case c;
  const double within = 0.15;
  const auto r = catena::pave::undecided_reach(c.paving, c.arcs, within);
  const double half_diagonal = 0.5 * std::hypot(0.1, 0.1);
  double worst = 0.0, beyond = 0.0, maybe_beyond = 0.0, undecided = 0.0;
  for (const Cell& cell : c.paving.cells) {
    if (cell.kind != CellKind::undecided) continue;
    undecided += cell.area();
    double cell_worst = 0.0;
    for (int a = 0; a <= 4; ++a)
      for (int b = 0; b <= 4; ++b) {
        const double x = cell.x0 + (cell.x1 - cell.x0) * a / 4, y = cell.y0 + (cell.y1 - cell.y0) * b / 4;
        cell_worst = std::max(cell_worst, sampled_distance(c.arcs, x, y));
      }
    worst = std::max(worst, cell_worst);
    if (cell_worst > within + 1e-3) beyond += cell.area();  // certainly beyond: counted by the bound too
    // The bound is the centre's distance plus the half diagonal, at most cell_worst plus it: a
    // cell nowhere farther than within minus the half diagonal is not counted.
    if (cell_worst + half_diagonal + 1e-3 > within) maybe_beyond += cell.area();
  }
  EXPECT_GE(r.reach, worst);
  EXPECT_LE(r.reach, worst + half_diagonal + 1e-3);  // at most a half diagonal more
  EXPECT_GE(r.area_beyond, beyond - 1e-12);
  EXPECT_LE(r.area_beyond, maybe_beyond + 1e-12);
  EXPECT_GT(beyond, 0.0);
  EXPECT_LT(maybe_beyond, undecided);  // some undecided cells lie on the arcs: not counted
}

TEST(UndecidedReach, NoUndecidedCellsAndNoArcs) {
  Case c;
  const auto with_arcs_none = catena::pave::undecided_reach(c.paving, {}, 0.01);
  EXPECT_EQ(with_arcs_none.reach, std::numeric_limits<double>::infinity());
  for (Cell& cell : c.paving.cells) cell.kind = CellKind::outside;
  const auto none = catena::pave::undecided_reach(c.paving, c.arcs, 0.01);
  EXPECT_EQ(none.reach, 0.0);
  EXPECT_EQ(none.area_beyond, 0.0);
}

}  // namespace
