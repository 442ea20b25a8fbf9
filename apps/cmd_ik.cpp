// catena ik ROBOT --pose x,y,z[,roll,pitch,yaw] [--json]: the floating-point IK at one pose.
// For more than 6 cables the IK is a variety: the solution shown is the argmin of the tension
// margin (robots/redundant.hpp), and the margin itself is printed (min over the variety of the
// largest tension, its active cables and KKT multipliers, the distance to T; --tension A bounds
// the tension at the winch instead of at B), with the ideal-cable LP margin beside it.
//
// The command is a few small functions so that the certified enumeration of every IK
// solution (`--all`, solvers' branch-and-prune) can plug in at ik_solutions().
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "catena/robots/ik.hpp"
#include "catena/robots/ik_enumeration.hpp"
#include "catena/robots/request.hpp"
#include "catena/robots/model.hpp"
#include "catena/robots/ideal.hpp"
#include "catena/robots/redundant.hpp"
#include "catena/robots/robot.hpp"
#include "catena/robots/robot_checks.hpp"
#include "command.hpp"
#include "common.hpp"

namespace {

using catena::app::InputError;

struct IkRequest {
  std::string robot;
  std::string pose;
  bool json = false;
  bool all = false;      // --all: the certified enumeration of every solution
  double lmax = 100.0;   // --lmax [m]: the enumeration's bound on L0 (a slice's L_max is the tracer's)
  int threads = 1;       // --threads
  std::string tension = "B";  // --tension: the margin bounds the tension at B or at A
  std::optional<double> T;    // --T [N]; not given: the robot file's
};

// The tension limit of the request: --T, else the robot file's (robots/request.hpp).
double tension_limit(const IkRequest& req, const catena::Robot& robot) {
  try {
    return catena::tension_limit(robot, req.T);
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
}

// n > 6: the tension margin at the pose, and the ideal-cable LP margin.
struct MarginReport {
  catena::TensionMargin sagging;
  catena::IdealMargin ideal;
  std::string tension;
  double T = 0.0;
};

MarginReport margin_at(const IkRequest& req, const catena::Robot& robot, const catena::CdprModel& model,
                       const Eigen::Vector3d& C) {
  if (req.tension != "A" && req.tension != "B")
    throw InputError("--tension '" + req.tension + "': expected A or B");
  MarginReport r;
  r.tension = req.tension;
  r.T = tension_limit(req, robot);
  catena::TensionMarginOptions opt;
  opt.tension = req.tension == "A" ? catena::LimitKind::tension_a : catena::LimitKind::tension_b;
  r.sagging = catena::tension_margin(model, C, opt);
  if (!r.sagging.ok) throw InputError(r.sagging.status);
  r.ideal = catena::ideal_margin(model, C);
  return r;
}

nlohmann::json margin_json(const MarginReport& m) {
  nlohmann::json active = nlohmann::json::array();
  for (int a : m.sagging.active) active.push_back(a + 1);
  nlohmann::json ideal_active = nlohmann::json::array();
  for (int a : m.ideal.active) ideal_active.push_back(a + 1);
  const bool has_T = m.T > 0.0;
  return {{"tension", m.tension},
          {"value", m.sagging.margin},
          {"active", active},
          {"multipliers", m.sagging.multipliers},
          {"tensions", m.sagging.tension},
          {"T", has_T ? nlohmann::json(m.T) : nlohmann::json(nullptr)},
          {"distance_to_T", has_T ? nlohmann::json(m.T - m.sagging.margin) : nlohmann::json(nullptr)},
          {"inside", has_T ? nlohmann::json(m.sagging.margin <= m.T) : nlohmann::json(nullptr)},
          {"residual", m.sagging.residual},
          {"iterations", m.sagging.iterations},
          {"ideal", m.ideal.ok ? nlohmann::json({{"value", m.ideal.margin},
                                                 {"active", ideal_active},
                                                 {"tensions", m.ideal.tension}})
                               : nlohmann::json(nullptr)}};
}

void print_margin(const MarginReport& m) {
  std::printf("tension margin (min over the IK variety of the largest tension at %s): %.4f N, active cables",
              m.tension.c_str(), m.sagging.margin);
  for (int a : m.sagging.active) std::printf(" %d", a + 1);
  std::printf(" (multipliers");
  for (int a : m.sagging.active) std::printf(" %.4g", m.sagging.multipliers[a]);
  std::printf(")\n");
  if (m.T > 0.0)
    std::printf("T = %g N: %s, distance to T %.4f N\n", m.T, m.sagging.margin <= m.T ? "inside" : "outside",
                m.T - m.sagging.margin);
  if (m.ideal.ok)
    std::printf("ideal cables (LP): margin %.4f N\n", m.ideal.margin);
  else
    std::printf("ideal cables (LP): %s\n", m.ideal.status.c_str());
}

// "x,y,z" or "x,y,z,roll,pitch,yaw" (metres, degrees); every number finite (robots/request.hpp).
std::vector<double> parse_pose(const std::string& text) {
  try {
    return catena::parse_pose(text);
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
}

// A path, or the name of a shipped robot file (robots/<name>.json).
catena::Robot load(const std::string& name) {
  try {
    return catena::load_robot(catena::app::resolve_robot(name));
  } catch (const catena::RobotFileError& e) {
    throw InputError(e.what());
  }
}

// The hook for `--all`: today the floating-point solution from the ideal-cable start.
std::vector<catena::IkSolution> ik_solutions(const catena::CdprModel& model, const Eigen::Vector3d& C) {
  try {
    return {catena::solve_ik(model, C)};
  } catch (const catena::PoseOutsideWorkspace& e) {
    throw InputError(e.what());
  }
}

nlohmann::json to_json(const catena::Robot& robot, const std::vector<double>& pose,
                       const std::vector<catena::IkSolution>& sols) {
  nlohmann::json out;
  out["robot"] = robot.name;
  out["pose"] = pose;
  out["solutions"] = nlohmann::json::array();
  for (const auto& s : sols) {
    nlohmann::json js;
    js["cables"] = nlohmann::json::array();
    for (const auto& c : s.cables)
      js["cables"].push_back({{"Fx", c.Fx}, {"Fz", c.Fz}, {"L0", c.L0}, {"tension_B", c.tension_B},
                              {"tension_A", c.tension_A}, {"lowest_z", c.lowest_z}});
    js["residual"] = s.residual;
    js["residual_cables"] = s.residual_cables;
    js["residual_equilibrium"] = s.residual_equilibrium;
    js["method"] = s.method;
    out["solutions"].push_back(js);
  }
  return out;
}

void print_table(const catena::Robot& robot, const std::vector<double>& pose,
                 const std::vector<catena::IkSolution>& sols) {
  std::printf("%s at (%g, %g, %g) m, roll-pitch-yaw (%g, %g, %g) deg\n", robot.name.c_str(), pose[0],
              pose[1], pose[2], pose[3], pose[4], pose[5]);
  int k = 0;
  for (const auto& s : sols) {
    std::printf("solution %d (%s)\n", ++k, s.method.c_str());
    std::printf("%5s %12s %12s %12s %12s %12s %12s\n", "cable", "Fx [N]", "Fz [N]", "L0 [m]",
                "T_B [N]", "T_A [N]", "lowest z [m]");
    for (std::size_t i = 0; i < s.cables.size(); ++i) {
      const auto& c = s.cables[i];
      std::printf("%5zu %12.4f %12.4f %12.5f %12.4f %12.4f %12.5f\n", i + 1, c.Fx, c.Fz, c.L0,
                  c.tension_B, c.tension_A, c.lowest_z);
    }
    std::printf("residual %.3g (cables %.3g m, equilibrium %.3g of the weight)\n", s.residual,
                s.residual_cables, s.residual_equilibrium);
  }
}

// ---- --all: every IK solution, certified ---------------------------------------------------
nlohmann::json interval_json(const catena::Interval& x) { return {x.lo(), x.hi()}; }

nlohmann::json enumeration_json(const catena::Robot& robot, const std::vector<double>& pose,
                                const catena::IkEnumeration& e, double T, double lmax) {
  nlohmann::json out;
  out["robot"] = robot.name;
  out["pose"] = pose;
  out["T"] = T;
  out["L_max"] = lmax;
  out["solutions"] = nlohmann::json::array();
  for (const auto& s : e.solutions) {
    nlohmann::json js;
    js["certified"] = true;
    js["width"] = s.width;
    js["cables"] = nlohmann::json::array();
    for (int i = 0; i < 6; ++i)
      js["cables"].push_back({{"Fx", s.q[3 * i]}, {"Fz", s.q[3 * i + 1]}, {"L0", s.q[3 * i + 2]},
                              {"Fx_box", interval_json(s.box[3 * i])},
                              {"Fz_box", interval_json(s.box[3 * i + 1])},
                              {"L0_box", interval_json(s.box[3 * i + 2])}});
    out["solutions"].push_back(js);
  }
  out["undecided"] = nlohmann::json::array();
  for (const auto& u : e.undecided) {
    nlohmann::json box = nlohmann::json::array();
    for (const auto& x : u.box) box.push_back(interval_json(x));
    out["undecided"].push_back({{"box", box}, {"reason", u.reason}});
  }
  out["stats"] = {{"boxes", e.stats.boxes},           {"pieces", e.stats.pieces},
                  {"candidates", e.stats.candidates}, {"charts", e.stats.charts},
                  {"seconds", e.stats.seconds},
                  {"seconds_curves", e.stats.seconds_curves}, {"truncated", e.stats.truncated}};
  return out;
}

void print_enumeration(const catena::Robot& robot, const std::vector<double>& pose,
                       const catena::IkEnumeration& e, double T, double lmax) {
  std::printf("%s at (%g, %g, %g) m: %zu certified IK solution(s), %zu undecided box(es), tension <= %g N, L0 <= %g m\n",
              robot.name.c_str(), pose[0], pose[1], pose[2], e.solutions.size(), e.undecided.size(), T, lmax);
  int k = 0;
  for (const auto& s : e.solutions) {
    std::printf("solution %d (certified, box width %.2e)\n", ++k, s.width);
    std::printf("%5s %12s %12s %12s %12s\n", "cable", "Fx [N]", "Fz [N]", "L0 [m]", "T_B [N]");
    for (int i = 0; i < 6; ++i)
      std::printf("%5d %12.4f %12.4f %12.5f %12.4f\n", i + 1, s.q[3 * i], s.q[3 * i + 1], s.q[3 * i + 2],
                  std::hypot(s.q[3 * i], s.q[3 * i + 1]));
  }
  for (const auto& u : e.undecided) {
    std::printf("undecided (%s):", u.reason.c_str());
    for (int i = 0; i < 6; ++i) std::printf(" L0_%d [%.6g, %.6g]", i + 1, u.box[3 * i + 2].lo(), u.box[3 * i + 2].hi());
    std::printf("\n");
  }
  std::printf("%ld boxes in %d charts, %ld curve pieces, %.3f s (curves %.3f s)%s\n", e.stats.boxes, e.stats.charts,
              e.stats.pieces, e.stats.seconds, e.stats.seconds_curves, e.stats.truncated ? ", TRUNCATED" : "");
}

int run_ik_all(const IkRequest& req, const catena::Robot& robot, const std::vector<double>& pose,
               const catena::CdprModel& model, const Eigen::Vector3d& C) {
  catena::IkEnumerationOptions opt;
  opt.L_max = req.lmax;
  opt.threads = req.threads;
  try {
    catena::check_enumeration(robot, model, opt);
  } catch (const std::invalid_argument& err) {
    throw InputError(err.what());
  }
  const double T = tension_limit(req, robot);
  catena::app::progress("ik --all", "enumerating");
  catena::IkEnumeration e;
  try {
    e = catena::enumerate_ik(model, C, T, opt);
  } catch (const std::invalid_argument& err) {
    throw InputError(err.what());
  }
  if (req.json)
    std::cout << enumeration_json(robot, pose, e, T, req.lmax).dump(2) << "\n";
  else
    print_enumeration(robot, pose, e, T, req.lmax);
  return 0;
}

int run_ik(const IkRequest& req) {
  const catena::Robot robot = load(req.robot);
  std::vector<double> pose = parse_pose(req.pose);
  if (pose.size() == 3)
    for (int k = 0; k < 3; ++k) pose.push_back(robot.slice.rpy(k) * 180.0 / M_PI);
  const Eigen::Vector3d rpy = Eigen::Vector3d(pose[3], pose[4], pose[5]) * (M_PI / 180.0);
  const Eigen::Vector3d C(pose[0], pose[1], pose[2]);
  try {
    catena::check_ik_pose(robot, C, rpy);
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
  const catena::CdprModel model(robot, rpy);
  if (req.all) return run_ik_all(req, robot, pose, model, C);
  if (model.n() > 6) {
    const MarginReport m = margin_at(req, robot, model, C);
    const std::vector<catena::IkSolution> sols = {
        catena::describe_ik(model, C, m.sagging.q, "ipopt min-max + gauss-newton")};
    if (req.json) {
      nlohmann::json j = to_json(robot, pose, sols);
      j["margin"] = margin_json(m);
      std::cout << j.dump(2) << "\n";
    } else {
      print_table(robot, pose, sols);
      print_margin(m);
    }
    return 0;
  }
  const auto sols = ik_solutions(model, C);
  if (req.json)
    std::cout << to_json(robot, pose, sols).dump(2) << "\n";
  else
    print_table(robot, pose, sols);
  return 0;
}

const bool registered = catena::app::register_command(
    {"ik", "inverse kinematics of a robot at one pose (floating point)",
     [](catena::app::Options& sub) -> std::function<int()> {
       auto req = std::make_shared<IkRequest>();
       sub.option("robot", req->robot, "robot file (or the name of a shipped robot)").required();
       sub.option("--pose", req->pose, "x,y,z[,roll,pitch,yaw] in metres and degrees").required();
       sub.flag("--json", req->json, "one JSON object on stdout");
       sub.flag("--all", req->all, "every IK solution, certified (6 cables)");
       sub.option("--lmax", req->lmax, "with --all: largest unstrained cable length [m] (default 100)");
       sub.option("--threads", req->threads, "with --all: threads (default 1)");
       sub.option("--T", req->T, "tension limit [N]: --all bounds the solutions by it, n > 6 compares the margin to it (default: the robot file's)");
       sub.option("--tension", req->tension,
                  "more than 6 cables: the margin bounds the tension at B (default, the paper's) or A");
       return [req] { return run_ik(*req); };
     }});

}  // namespace
