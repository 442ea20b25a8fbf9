// verify/: proves, without trusting the tracer's certificates, what a workspace report states.
//
//   verify_report(report, options) -> VerificationResult
//     For every item of the report (arc vertices, end-points, crossings, singular points) a box
//     around the reported numbers (pose and IK unknowns, radius `tolerance` relative to each
//     number, at least to 1; a point refused at that radius is tried again at 10 times it, up to
//     max_tolerance (1e-8 by default), and the radius used is reported) and a proof, in outward-rounded
//     intervals (precision 53: catena::Interval; 113, 256: MpfrInterval), that the box holds
//     exactly one solution of the item's own system:
//       arc vertex     BorderSystem<n, n - 5> (the arc's leading constraints: one for 6 cables,
//                      three for 8; the pose coordinate along which the curve's tangent is
//                      larger is fixed at its reported value) or, at an arc's end that is an
//                      end-point, BorderSystem<n, n - 4>;
//       end-point      BorderSystem<n, n - 4> (two constraints for 6 cables, four for 8), x and
//                      y free;
//       crossing       the (6n + 2)-square system of two IK solutions at one pose (families.hpp);
//       singular point SingularSystem<6> (IK, J v = 0, c . v = 1); 8 cables: not verified
//                      (reported as not certified).
//     Cable counts 6 and 8; a vertex's q has 3n entries.
//     8 cables, stationary pieces (k < n - 5 leading constraints: the min-max tension reached
//                      with fewer cables at T): a vertex is (q, mu, lambda) on KktFamily<n, k>
//                      (robots/kkt_systems.hpp) with one pose coordinate fixed; an end vertex
//                      where the piece meets one with one more constraint at its bound (another
//                      cable at T) or one cable less (a multiplier at 0) is proven on
//                      KktEvent<n, k> instead (that equation added, x and y free), and the
//                      adjacent piece proves that constraint monotone up to it.
//     8 cables, the border item of an arc labelled outer, interior or mixed (and of every
//     stationary piece): the KKT multipliers lambda of the min-max tension problem for its
//     leading constraints, enclosed over every tube of every piece (below). On an arc of n - 5
//     constraints the stationarity rows are linear in the multipliers given (q, x, y): a square
//     3n x 3n interval system over the tube's enclosure, solved by Krawczyk (catena/verify/
//     multipliers.hpp); a tube part whose signs stay undecided is halved (up to 6 times, while
//     halving narrows them). On a
//     stationary piece lambda is an unknown of the piece's own tubes. Outer: every lambda > 0
//     over the whole arc, except that at an end whose stop is "split" the vanishing multiplier
//     may instead be proven monotone (d lambda / ds enclosed from the same linear system
//     differentiated along the curve) with its simple zero within a stated
//     distance of the end vertex. Interior: some lambda < 0 proven everywhere. Mixed: never
//     certified, the note gives the lengths proven outer, inside and undecided. First order only:
//     the second-order condition is not proven (said in the note of stationary pieces).
//     Each piece of an arc between two consecutive vertices gets a tube (box_test.hpp): for
//     every value of its parameter exactly one solution, no other constraint at its bound,
//     linked to the certified boxes of both vertices (hence no change of branch); the report
//     states a guaranteed bound on the Hausdorff distance between the drawn segment and the
//     true border. An arc is certified when all its vertices and pieces are.
//   The robot is re-read from its file and the model rebuilt; the only numbers taken from the
//   report are the slice (z, R, T, limits, model, tension kind) and the reported values, which
//   are the centres of the boxes.
//
//   compare_reports(a, b) -> Comparison   (compare.hpp)
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "catena/report/report.hpp"
#include "catena/robots/model.hpp"
#include "catena/robots/robot.hpp"

namespace catena::verify {

// Bad input (unreadable report, robot file missing or not matching, unknown precision): the
// message is one line; the CLI exits with 2.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct VerifyOptions {
  int precision = 53;          // 53: Interval; otherwise MPFR bits (>= 53)
  int threads = 1;
  bool hansen_sengupta = false;  // point tests: Hansen-Sengupta instead of Krawczyk
  // Box radius around each reported number: tolerance * max(|value|, 1) + absolute.
  double tolerance = 1e-9;
  double absolute = 1e-12;
  // A point item (vertex, end-point, crossing) refused at `tolerance` is tried again at 10, 100...
  // times it, up to this; ItemResult::tolerance says which radius proved it. Below 10 times
  // `tolerance`: no retry. Default 1e-8: at 1e-7 an end-point moved by 1e-6 m at |x| = 10 m would
  // be accepted (tests/verify: TamperedFoldEndsAreRefused).
  double max_tolerance = 1e-8;
  double max_hausdorff = 0.0;  // > 0: pieces whose Hausdorff bound exceeds it are refused
  int max_bisections = 12;     // of a piece's parameter interval (8 left one sharply turning piece of COGIRO unproven)
  bool pieces = true;          // certify the arc pieces (tubes)
  // The tracer's own pass: a piece of a certified report that states no Hausdorff bound yet
  // (Vertex::hausdorff 0) is not refused for it; certify_by_verify then states the proven bound.
  bool state_hausdorff = false;
  std::filesystem::path robot_file;  // empty: robots/<name>.json of the report's robot
  const Robot* robot = nullptr;      // or the robot itself (the tracer's case)
  std::function<void(const std::string& stage, const std::string& message)> progress;
  // Polled by the calling thread after each item; when it returns true the remaining items are
  // skipped and verify_report throws workspace::Cancelled (catena/report/cancelled.hpp).
  std::function<bool()> cancelled;
};

// What an item of the result proves: one of the report's items (vertex ... border) or a claim of
// the report as a whole (topology ... branches, verify/certificate.hpp).
enum class ItemKind {
  vertex, piece, end_point, crossing, singular_point, arc, border,
  topology, region, regions, branches,
};
// The JSON and message spelling: "vertex", "end_point", ...
const char* to_string(ItemKind k);
inline std::ostream& operator<<(std::ostream& os, ItemKind k) { return os << to_string(k); }

struct ItemResult {
  ItemKind kind = ItemKind::vertex;
  int arc = -1;       // arc id (vertices, pieces, arcs), -1 otherwise
  int index = 0;      // vertex / piece index within the arc, or the item's id
  bool certified = false;
  std::string reason;     // empty when certified: "no unique solution: ...", "side condition
                          // undecided: ...", "singular: ...", "link: ...", "hausdorff: ..."
  std::string note;       // what a certified item proved beyond its kind (border: lengths)
  double radius = 0.0;    // pose radius [m]: |true - reported| bound in x, y (max)
  double radius_q = 0.0;  // max over the IK unknowns of |true - reported| / max(1, |reported|)
  double tolerance = 0.0; // point items: the relative box radius at which they were proven
  double hausdorff = 0.0; // pieces and arcs: bound on the Hausdorff distance [m]
  int boxes = 0;          // pieces: number of tubes
  double x = 0.0, y = 0.0;
};

struct VerificationResult {
  int precision = 53;
  std::string method;
  std::vector<ItemResult> items;
  int certified = 0, not_certified = 0;
  std::map<ItemKind, std::pair<int, int>> by_kind;  // kind -> (certified, not certified)
  double hausdorff = 0.0;  // max over certified arcs
  bool all_certified() const { return not_certified == 0; }
};

// The model of the report's slice, rebuilt from the robot (checks that the robot matches the
// report: cable count and anchors). Throws InputError.
CdprModel model_for_report(const workspace::Report& report, const Robot& robot);
// The same from a slice, its cable count and anchors (`what` names the file in messages).
CdprModel model_for_slice(const workspace::Slice& slice, int cables, const std::vector<std::array<double, 3>>& anchors,
                          const Robot& robot, const std::string& what);
// robots/<lower-case name>.json, or the given file; throws InputError.
Robot robot_for_report(const workspace::Report& report, const VerifyOptions& options);
// The same for a file (`what`: report, paving) that names its robot `name`.
Robot robot_for_name(const std::string& name, const VerifyOptions& options, const std::string& what);

VerificationResult verify_report(const workspace::Report& report, const VerifyOptions& options = {});

// The per-scalar and per-cable-count implementations (verify_interval.cpp, verify_mpfr.cpp: 6
// cables; verify_interval_8.cpp, verify_mpfr_8.cpp: 8 cables).
namespace detail {
struct Context;
void run_items(const Context& ctx, std::vector<ItemResult>& out);
void run_items_mpfr(const Context& ctx, std::vector<ItemResult>& out);
void run_items_8(const Context& ctx, std::vector<ItemResult>& out);
void run_items_mpfr_8(const Context& ctx, std::vector<ItemResult>& out);
}  // namespace detail

}  // namespace catena::verify
