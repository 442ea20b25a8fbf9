// The closed sets of names of a workspace report (constraint kinds, stop reasons, border roles,
// cable models) and of a paving (cell kinds, why a cell is outside or undecided, where the window
// comes from). Code branches on the enums; a name is a word only at the JSON boundary
// (docs/report.md), through to_string and its inverse parse_name, which gives nothing for a word
// outside the set.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace catena::workspace {


// The cable model of the slice and the tension bounded: B, the paper's H_j = Fx^2 + Fz^2 <= T^2;
// A, the exact tension at the upper end.
enum class CableModel { sagging, ideal };
enum class TensionForm { A, B };

// A constraint at its bound: H_j = T^2 (tension), the cable slack (slack, ideal cables), L0_j =
// L_max (length), the lowest point of cable j at h (altitude), the IK Jacobian singular (singular).
enum class ConstraintKind { tension, slack, length, altitude, singular };

// Why the continuation of an arc stopped, in one direction. The first eight are the tracer's
// (start: the backward side of an arc seeded at a pose); the last three end the pieces of n > 6
// cables (workspace/src/redundant_kkt.hpp): split (the piece goes on as another arc), multiplier
// (one multiplier reaches 0), cable_at_T (an inactive cable reaches the tension limit).
enum class StopKind { end_point, start, closed, singular, lost, bound, steps, range, split, multiplier, cable_at_T };
struct Stop {
  StopKind kind = StopKind::steps;
  // cable_at_T: the cable (1..n); the traced arc that splits there ("cable 3 at T, split of arc
  // 5"), or untraced when none does ("cable 3 at T, untraced arc"), or neither ("cable 3 at T").
  int cable = 0;
  int arc = -1;
  bool untraced = false;
  bool operator==(const Stop&) const = default;
};

// n > 6: the arc's part of the border from the sides of its pieces. unclassified: not classified
// (6 cables; no "border" in the JSON); none: no side was decided.
enum class BorderRole { unclassified, none, outer, interior, mixed, outside };

// A probe's direction from a crossing, and why it stopped.
enum class Direction { x_plus, x_minus, y_plus, y_minus };
enum class ProbeStop { singular, outside, range, steps };

// A paving's cells (paving.hpp).
enum class CellKind { inside, outside, undecided };

// Why an outside cell is outside.
//   equilibrium: the wrench direction y has y . (sum of cable wrenches + external wrench) < 0 for
//                every pose of the cell and every admissible force of every cable;
//   length:      cable `cable`'s chord is longer than the longest admissible cable can stretch.
enum class OutsideReason { equilibrium, length };

// Why an undecided cell is undecided.
//   min_cell:   at the minimal cell size, neither proof succeeded;
//   no_solution: a small cell (at most 16 minimal cells) that no admissible IK solution is near
//               and whose centre the relaxation does not exclude (a smaller cell would not help
//               the tests this paving runs);
//   max_cells:  the cell budget ran out before the cell was processed;
//   cancelled:  the run was cancelled before the cell was processed.
enum class UndecidedReason { min_cell, no_solution, max_cells, cancelled };

// Where the window comes from: derived (proven to contain W, robots' horizontal equilibrium) or
// given by the user (W may extend beyond it: the bounds are then bounds within the window).
enum class WindowSource { derived, given };

// Names<E>::words: each value of E with its JSON word.
template <class E>
struct Names;
template <class E, std::size_t K>
using Words = std::array<std::pair<E, std::string_view>, K>;
template <>
struct Names<CableModel> {
  static constexpr Words<CableModel, 2> words{{{CableModel::sagging, "sagging"}, {CableModel::ideal, "ideal"}}};
};
template <>
struct Names<TensionForm> {
  static constexpr Words<TensionForm, 2> words{{{TensionForm::A, "A"}, {TensionForm::B, "B"}}};
};
template <>
struct Names<ConstraintKind> {
  static constexpr Words<ConstraintKind, 5> words{{{ConstraintKind::tension, "tension"},
                                                   {ConstraintKind::slack, "slack"},
                                                   {ConstraintKind::length, "length"},
                                                   {ConstraintKind::altitude, "altitude"},
                                                   {ConstraintKind::singular, "singular"}}};
};
// cable_at_T is not here: its word names its cable, "cable 3 at T" (to_string and parse_name of Stop).
template <>
struct Names<StopKind> {
  static constexpr Words<StopKind, 10> words{{{StopKind::end_point, "end-point"},
                                              {StopKind::start, "start"},
                                              {StopKind::closed, "closed"},
                                              {StopKind::singular, "singular"},
                                              {StopKind::lost, "lost"},
                                              {StopKind::bound, "bound"},
                                              {StopKind::steps, "steps"},
                                              {StopKind::range, "range"},
                                              {StopKind::split, "split"},
                                              {StopKind::multiplier, "multiplier"}}};
};
// unclassified is not here: it has no word (the JSON leaves "border" out).
template <>
struct Names<BorderRole> {
  static constexpr Words<BorderRole, 5> words{{{BorderRole::none, "none"},
                                               {BorderRole::outer, "outer"},
                                               {BorderRole::interior, "interior"},
                                               {BorderRole::mixed, "mixed"},
                                               {BorderRole::outside, "outside"}}};
};
template <>
struct Names<Direction> {
  static constexpr Words<Direction, 4> words{
      {{Direction::x_plus, "x+"}, {Direction::x_minus, "x-"}, {Direction::y_plus, "y+"}, {Direction::y_minus, "y-"}}};
};
template <>
struct Names<ProbeStop> {
  static constexpr Words<ProbeStop, 4> words{{{ProbeStop::singular, "singular"},
                                              {ProbeStop::outside, "outside"},
                                              {ProbeStop::range, "range"},
                                              {ProbeStop::steps, "steps"}}};
};

template <>
struct Names<CellKind> {
  static constexpr Words<CellKind, 3> words{
      {{CellKind::inside, "inside"}, {CellKind::outside, "outside"}, {CellKind::undecided, "undecided"}}};
};
template <>
struct Names<OutsideReason> {
  static constexpr Words<OutsideReason, 2> words{
      {{OutsideReason::equilibrium, "equilibrium"}, {OutsideReason::length, "length"}}};
};
template <>
struct Names<UndecidedReason> {
  static constexpr Words<UndecidedReason, 4> words{{{UndecidedReason::min_cell, "min-cell"},
                                                    {UndecidedReason::no_solution, "no-solution"},
                                                    {UndecidedReason::max_cells, "max-cells"},
                                                    {UndecidedReason::cancelled, "cancelled"}}};
};
template <>
struct Names<WindowSource> {
  static constexpr Words<WindowSource, 2> words{{{WindowSource::derived, "derived"}, {WindowSource::given, "given"}}};
};

// The JSON word of v ("" for BorderRole::unclassified).
template <class E>
  requires requires { Names<E>::words; }
std::string to_string(E v) {
  for (const auto& [e, w] : Names<E>::words)
    if (e == v) return std::string(w);
  return "";
}
std::string to_string(const Stop& v);
// The value a word names, or nothing for a word outside the set.
template <class E>
std::optional<E> parse_name(std::string_view s) {
  for (const auto& [e, w] : Names<E>::words)
    if (s == w) return e;
  return std::nullopt;
}
template <>
std::optional<Stop> parse_name<Stop>(std::string_view s);
// "a, b, c": the words of E, for messages.
template <class E>
std::string word_list() {
  std::string out;
  for (const auto& [e, w] : Names<E>::words) out += (out.empty() ? "" : ", ") + std::string(w);
  return out;
}

}  // namespace catena::workspace
