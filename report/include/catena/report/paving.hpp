// A paving of a slice: a window of the (x, y) plane cut into cells, each proven inside the
// workspace W, proven outside it, or undecided (docs/paving.md). `catena pave` writes it, verify
// re-proves every cell from the certificate the cell carries.
//
// W = {(x, y) : some IK solution with L0 <= L_max satisfies every constraint of the slice}, over
// all IK branches. Inside: for every pose of the cell an IK solution is proven (parametric
// Krawczyk around the cell's chord) and every slice constraint holds strictly over its
// enclosure. Outside: for every pose of the cell no force system of cables in their vertical
// planes balances the platform within the tension limit (a dual wrench direction y), or a cable
// cannot reach. Undecided: neither, with the reason; never dropped.
// So area(inside) <= area(W within the window) <= area(window) - area(outside).
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include "catena/report/report.hpp"

namespace catena::workspace {

// CellKind, OutsideReason, UndecidedReason and WindowSource: names.hpp, with their JSON words.

// The parametric Krawczyk certificate of an inside cell. The unknowns u are the IK unknowns q
// (model.hpp layout) without the L0 of the `fixed` cables (n > 6: a particular solution with
// n - 6 lengths fixed). Chord: c(x, y) = u + du_dx hx + du_dy hy + du_dxx hx^2 / 2 + du_dxy hx hy +
// du_dyy hy^2 / 2 with hx = x - xm, hy = y - ym, (xm, ym) the
// cell's centre. For every pose of the cell the IK has exactly one zero in c + [-radius, radius].
struct InsideCertificate {
  std::vector<int> fixed;      // 1-based cables whose L0 is fixed (empty for 6 cables)
  std::vector<double> L0;      // their unstrained lengths [m]
  std::vector<double> u;       // at the centre
  std::vector<double> du_dx, du_dy;
  std::vector<double> du_dxx, du_dxy, du_dyy;
  std::vector<double> radius;  // per unknown
  int sheet = 0;               // sign of det J_q over the cell (6 cables), 0 otherwise
};

struct OutsideCertificate {
  OutsideReason reason = OutsideReason::equilibrium;
  std::array<double, 6> y{};   // equilibrium: (force, moment) direction, platform weights
  int cable = 0;               // length: 1-based
};

struct Cell {
  double x0 = 0.0, x1 = 0.0, y0 = 0.0, y1 = 0.0;
  CellKind kind = CellKind::undecided;
  InsideCertificate inside;    // kind == inside
  OutsideCertificate outside;  // kind == outside
  UndecidedReason undecided = UndecidedReason::min_cell;  // kind == undecided
  double area() const { return (x1 - x0) * (y1 - y0); }
};

struct Paving {
  std::string robot;
  int cables = 0;
  Slice slice;                        // the start pose seeds the search; step and certified are not used
  std::vector<std::array<double, 3>> anchors;  // the A_i, as in a report
  std::array<double, 4> window{};     // x0, x1, y0, y1
  WindowSource window_source = WindowSource::derived;
  double min_cell = 0.0;              // [m]
  std::vector<Cell> cells;            // disjoint, covering the window
  double inside_area = 0.0, outside_area = 0.0, undecided_area = 0.0;  // m^2
  std::map<std::string, double> timings;  // seconds per stage
  std::map<std::string, long> counts;
  std::vector<std::string> notes;
};

// The paving as JSON text (schema "catena-paving/1", docs/paving.md). The reader throws
// std::runtime_error with a one-line message naming the field when the JSON does not follow the
// schema (cells that do not tile the window among them).
std::string to_json_text(const Paving& p);
Paving paving_from_json_text(const std::string& text);

}  // namespace catena::workspace
