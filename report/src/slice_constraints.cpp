#include "catena/report/slice_constraints.hpp"

namespace catena::workspace {

std::vector<SliceConstraint> slice_constraints(const Slice& s, int n) {
  std::vector<SliceConstraint> cons;
  const LimitKind tension = s.tension == TensionForm::A ? LimitKind::tension_a : LimitKind::tension_b;
  for (int j = 0; j < n; ++j) cons.push_back({{ConstraintKind::tension, j + 1}, {tension, j, s.T}, 1.0});
  if (s.model == CableModel::ideal)
    for (int j = 0; j < n; ++j)
      cons.push_back({{ConstraintKind::slack, j + 1}, {LimitKind::tension_b, j, kSlackTension}, -1.0});
  if (s.L_max > 0.0)
    for (int j = 0; j < n; ++j) cons.push_back({{ConstraintKind::length, j + 1}, {LimitKind::length, j, s.L_max}, 1.0});
  if (s.has_h)
    for (int j = 0; j < n; ++j) cons.push_back({{ConstraintKind::altitude, j + 1}, {LimitKind::altitude, j, s.h}, -1.0});
  return cons;
}

}  // namespace catena::workspace
