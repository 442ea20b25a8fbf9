// The certified paving of a slice (report/paving.hpp, docs/paving.md):
//
//   pave(robot, slice, options)  the window cut by a quadtree into cells proven inside or outside
//                                the workspace, or undecided; every cell's certificate is the one
//                                verify re-proves (verify/cell_proof.hpp). The window, when none
//                                is given, is robots/force_bound.hpp's equilibrium_window, proven
//                                to contain every pose where the platform can be in equilibrium.
//                                Robots of 6 cables; throws std::invalid_argument for bad options.
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <string>

#include "catena/report/paving.hpp"
#include "catena/robots/model.hpp"
#include "catena/robots/robot.hpp"
#include "catena/workspace/tracer.hpp"

namespace catena::pave {

struct PavingOptions {
  std::optional<std::array<double, 4>> window;  // x0, x1, y0, y1; none: equilibrium_window
  double min_cell = 0.01;   // [m] cells are not split below this side
  long max_cells = 2'000'000;
  int threads = 1;
  std::function<void(const std::string& stage, const std::string& message)> progress;
  std::function<bool()> cancelled;  // polled between cells; true: stop, the rest undecided
};

// `slice`: the slice part of a trace's options (z, rpy, T, L_max, h_min, ideal, exact_tension).
workspace::Paving pave(const Robot& robot, const workspace::TraceOptions& slice, const PavingOptions& options);

}  // namespace catena::pave
