// verify/: proves, without trusting the tracer's certificates, what a workspace report states.
//
//   verify_report(report, options) -> VerificationResult
//     For every item of the report (arc vertices, end-points, crossings, singular points) a box
//     around the reported numbers (pose and IK unknowns, radius `tolerance` relative to each
//     number, at least to 1) and a proof, in outward-rounded intervals (precision 53: catena::Interval; 113,
//     256: MpfrInterval), that the box holds exactly one solution of the item's own system:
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
//     8 cables: an arc whose report says border "outer" gets a "border" item, certified when at
//     every vertex the KKT multipliers of the min-max tension problem for its three leading
//     cables, enclosed over the vertex's certified box, are all positive (robots/redundant.hpp).
//     and that over the box's enclosure every other constraint holds strictly (H_k < T^2, L0 <
//     L_max, lowest point above h) and Fx_i > 0.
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
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "catena/robots/model.hpp"
#include "catena/robots/robot.hpp"
#include "catena/workspace/report.hpp"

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
  double max_hausdorff = 0.0;  // > 0: pieces whose Hausdorff bound exceeds it are refused
  int max_bisections = 8;      // of a piece's parameter interval
  bool pieces = true;          // certify the arc pieces (tubes)
  std::filesystem::path robot_file;  // empty: robots/<name>.json of the report's robot
  const Robot* robot = nullptr;      // or the robot itself (the tracer's case)
  std::function<void(const std::string& stage, const std::string& message)> progress;
};

struct ItemResult {
  std::string kind;   // vertex | piece | end_point | crossing | singular_point | arc | border
  int arc = -1;       // arc id (vertices, pieces, arcs), -1 otherwise
  int index = 0;      // vertex / piece index within the arc, or the item's id
  bool certified = false;
  std::string reason;     // empty when certified: "no unique solution: ...", "side condition
                          // undecided: ...", "singular: ...", "link: ...", "hausdorff: ..."
  std::string note;       // what a certified item proved beyond its kind (border: lengths)
  double radius = 0.0;    // pose radius [m]: |true - reported| bound in x, y (max)
  double radius_q = 0.0;  // max over the IK unknowns of |true - reported| / max(1, |reported|)
  double hausdorff = 0.0; // pieces and arcs: bound on the Hausdorff distance [m]
  int boxes = 0;          // pieces: number of tubes
  double x = 0.0, y = 0.0;
};

struct VerificationResult {
  int precision = 53;
  std::string method;
  std::vector<ItemResult> items;
  int certified = 0, not_certified = 0;
  std::map<std::string, std::pair<int, int>> by_kind;  // kind -> (certified, not certified)
  double hausdorff = 0.0;  // max over certified arcs
  bool all_certified() const { return not_certified == 0; }
};

// The model of the report's slice, rebuilt from the robot (checks that the robot matches the
// report: cable count and anchors). Throws InputError.
CdprModel model_for_report(const workspace::Report& report, const Robot& robot);
// robots/<lower-case name>.json, or the given file; throws InputError.
Robot robot_for_report(const workspace::Report& report, const VerifyOptions& options);

VerificationResult verify_report(const workspace::Report& report, const VerifyOptions& options = {});

// {"summary": {"items", "certified", "not_certified", "by_kind", ...}, "items": [...]}
nlohmann::json to_json(const VerificationResult& r);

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
