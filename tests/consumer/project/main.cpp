// Traces the default MARIONET-CRANE slice in floating point with the installed libraries and
// verifies its end-points: what a C++ user of the CMake package writes.
#include <cstdio>

#include "catena/report/report.hpp"
#include "catena/robots/ik.hpp"
#include "catena/robots/robot.hpp"
#include "catena/verify/verify.hpp"
#include "catena/workspace/trace_request.hpp"
#include "catena/workspace/tracer.hpp"

int main() {
  const catena::Robot robot = catena::load_robot(ROBOTS_DIR "/marionet-crane.json");
  const catena::CdprModel model(robot);
  const catena::IkSolution ik = catena::solve_ik(model, Eigen::Vector3d(2, 8, 2));
  catena::workspace::TraceRequest request;
  request.certified = false;
  const catena::workspace::Report rep = catena::workspace::trace(robot, catena::workspace::trace_options(robot, request));
  catena::verify::VerifyOptions vo;
  vo.robot = &robot;
  vo.pieces = false;
  const catena::verify::VerificationResult v = catena::verify::verify_report(rep, vo);
  std::printf("%s: L0_1 %.6f m at (2, 8, 2); %zu arcs, %zu end-points, area %.3f m^2; end-points certified %d\n",
              robot.name.c_str(), ik.q[2], rep.arcs.size(), rep.end_points.size(), rep.union_area,
              v.by_kind.count(catena::verify::ItemKind::end_point) ? v.by_kind.at(catena::verify::ItemKind::end_point).first : 0);
  return 0;
}
