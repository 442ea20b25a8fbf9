// Private: the tracer of the stationary pieces (redundant_kkt.hpp), split by the number k of
// cables at T so that each family's instantiations compile in a file of their own:
// redundant_kkt_pieces.hxx defines the k-templated members, redundant_kkt_<k>.cpp instantiates
// them for n = 8, and the extern declarations below keep every other file from doing it again.
#pragma once

#include <deque>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "catena/robots/kkt_systems.hpp"
#include "redundant_kkt.hpp"

namespace catena::workspace::detail::pieces {

// Where a piece starts: a point of the k-cable family (u of KktFamily<n, k>, as a vector) and the
// rule that picks the side: `dropped` (a constraint that left: go where it is below its bound) or
// `added` (a constraint that joined: go where its multiplier is positive).
struct Start {
  int k = 0;
  std::vector<int> cables;  // sorted constraint indices
  std::vector<double> u;
  int dropped = -1, added = -1;
  std::string origin;        // the arc's `start`
  Stop origin_event;         // its stop_backward
  int split = -1;            // index of the split point it comes from
};

// A refined split point of an (n - 5)-cable arc: lambda of `zero` (a constraint) is 0 there.
struct SplitPoint {
  int arc = -1;
  std::vector<int> cables;  // the arc's
  int zero = -1;            // the constraint whose multiplier vanishes
  std::vector<double> u;    // KktFamily<n, n - 5>
  double x = 0.0, y = 0.0;
  bool used = false;
};

template <int n>
class PieceTracer {
 public:
  static constexpr int K = n - 5, Q = 3 * n;

  PieceTracer(const StationaryInput& in, Report& rep, std::map<int, std::vector<int>>& leading,
              std::vector<std::vector<int>>& kkt)
      : in_(in), model_(*in.model), cons_(*in.cons), opt_(*in.opt), rep_(rep), leading_(leading), kkt_(kkt) {}

  void run();

 private:
  template <int k>
  KktFamily<n, k> family(const std::vector<int>& cables) const {
    KktFamily<n, k> f;
    f.model = &model_;
    f.z = opt_.z;
    f.scale = opt_.T;
    for (int j = 0; j < k; ++j) {
      f.limits[j] = cons_[cables[j]].lim;
      f.sign[j] = cons_[cables[j]].sign;
    }
    return f;
  }
  double violation(int c, const double* q) const { return cons_[c].sign * model_.limit_residual(cons_[c].lim, q); }
  bool is_tension(int c) const { return cons_[c].lead.kind == ConstraintKind::tension; }
  std::string cable_name(int c) const { return std::to_string(cons_[c].lead.cable); }
  void say(const std::string& m) const {
    if (in_.say) in_.say("stationary", m);
  }

  // The unit tangent of the family at u (kernel of its M x N Jacobian), scaled so that its pose
  // part has length 1. Empty when the kernel is not one-dimensional or the pose part vanishes.
  template <int k>
  std::optional<std::array<double, KktFamily<n, k>::N>> tangent(const KktFamily<n, k>& fam,
                                                                const std::array<double, KktFamily<n, k>::N>& u) const;
  void find_split_points();
  template <int k>
  void follow(const Start& s);
  template <int k>
  std::optional<std::array<double, KktFamily<n, k>::N>> refine(const KktEvent<n, k>& ev,
                                                               const std::array<double, KktFamily<n, k>::N>& a,
                                                               const std::array<double, KktFamily<n, k>::N>& b,
                                                               double t) const;
  bool piece_end_at(const std::vector<int>& cables, double x, double y) const;
  struct Pending;
  // Krawczyk at a vertex of a k-cable piece (see run()).
  template <int k>
  bool prove(const Pending& p) const;
  void dispatch(const Start& s);

  const StationaryInput& in_;
  const CdprModel& model_;
  const std::vector<Constraint>& cons_;
  const TraceOptions& opt_;
  Report& rep_;
  std::map<int, std::vector<int>>& leading_;
  std::vector<std::vector<int>>& kkt_;
  std::vector<SplitPoint> splits_;
  std::deque<Start> queue_;
  int first_piece_ = 0;
  long refused_splits_ = 0, unlinked_ = 0, krawczyk_ = 0, certified_ = 0, soc_failures_ = 0;
  long events_ = 0, events_certified_ = 0, shortened_ = 0;
  // The Krawczyk test of each vertex, run after the tracing (in parallel): the square system is
  // rebuilt from (arc, vertex, axis), KktFixed; an event vertex (where the piece starts, or stops
  // at a multiplier or a bound) on its KktEvent instead: `zero` >= 0 the multiplier that vanishes,
  // else `extra` >= 0 the constraint at its bound.
  struct Pending {
    int arc, vertex, axis;
    int zero = -1, extra = -1;
    bool event() const { return zero >= 0 || extra >= 0; }
  };
  std::vector<Pending> pending_;
};

// The pieces of n = 8 cables have k = 1 or 2 cables at T: their follow and Krawczyk test are
// compiled in redundant_kkt_1.cpp and redundant_kkt_2.cpp.
#define CATENA_PIECES_K(EXTERN, n, k)                                \
  EXTERN template void PieceTracer<n>::follow<k>(const Start& s); \
  EXTERN template bool PieceTracer<n>::prove<k>(const Pending& p) const;
CATENA_PIECES_K(extern, 8, 1)
CATENA_PIECES_K(extern, 8, 2)

}  // namespace catena::workspace::detail::pieces
