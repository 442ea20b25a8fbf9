// catena.ik and catena.ik_all: the floating-point IK at a pose, and the certified enumeration of
// every IK solution (robots/ik.hpp, robots/ik_enumeration.hpp, robots/redundant.hpp).
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <cmath>
#include <cstdio>

#include "catena/robots/ik.hpp"
#include "catena/robots/ik_enumeration.hpp"
#include "catena/robots/model.hpp"
#include "catena/robots/ideal.hpp"
#include "catena/robots/redundant.hpp"
#include "catena/robots/request.hpp"
#include "common.hpp"

namespace catena::python {

namespace {

// The pose as the command reads it: the numbers written as `--pose` text and parsed by the same
// function, so that a NaN or a wrong count gets the command's message.
std::vector<double> pose_of(const Robot& robot, const std::vector<double>& numbers) {
  std::string text;
  for (std::size_t k = 0; k < numbers.size(); ++k) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", numbers[k]);
    text += (k ? "," : "") + std::string(buf);
  }
  std::vector<double> pose;
  try {
    pose = parse_pose(text);
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
  if (pose.size() == 3)
    for (int k = 0; k < 3; ++k) pose.push_back(robot.slice.rpy(k) * 180.0 / M_PI);
  return pose;
}

// The model at the pose's orientation, once the pose is one the robot can hold (as `catena ik`).
CdprModel model_at(const Robot& robot, const std::vector<double>& pose) {
  const Eigen::Vector3d rpy = Eigen::Vector3d(pose[3], pose[4], pose[5]) * (M_PI / 180.0);
  try {
    check_ik_pose(robot, Eigen::Vector3d(pose[0], pose[1], pose[2]), rpy);
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
  return CdprModel(robot, rpy);
}

struct IkResult {
  IkSolution solution;
  nb::object margin = nb::none();  // n > 6: the tension margin (a dict), else None
};

nb::dict margin_dict(const TensionMargin& s, const IdealMargin& ideal, const std::string& tension, double T) {
  nb::dict d;
  std::vector<int> active;
  for (int a : s.active) active.push_back(a + 1);
  d["tension"] = tension;
  d["value"] = s.margin;
  d["active"] = active;
  d["multipliers"] = to_numpy(s.multipliers, {s.multipliers.size()});
  d["tensions"] = to_numpy(s.tension, {s.tension.size()});
  d["T"] = T;
  d["distance_to_T"] = T - s.margin;
  d["inside"] = s.margin <= T;
  d["residual"] = s.residual;
  d["iterations"] = s.iterations;
  if (ideal.ok) {
    nb::dict i;
    std::vector<int> ia;
    for (int a : ideal.active) ia.push_back(a + 1);
    i["value"] = ideal.margin;
    i["active"] = ia;
    i["tensions"] = to_numpy(ideal.tension, {ideal.tension.size()});
    d["ideal"] = i;
  } else {
    d["ideal"] = nb::none();
  }
  return d;
}

IkResult ik(const Robot& robot, const std::vector<double>& numbers, std::optional<double> T_in,
            const std::string& tension) {
  const std::vector<double> pose = pose_of(robot, numbers);
  const CdprModel model = model_at(robot, pose);
  const Eigen::Vector3d C(pose[0], pose[1], pose[2]);
  IkResult r;
  if (model.n() > 6) {
    if (tension != "A" && tension != "B") throw InputError("--tension '" + tension + "': expected A or B");
    double T;
    try {
      T = tension_limit(robot, T_in);
    } catch (const std::invalid_argument& e) {
      throw InputError(e.what());
    }
    TensionMarginOptions opt;
    opt.tension = tension == "A" ? LimitKind::tension_a : LimitKind::tension_b;
    TensionMargin s;
    IdealMargin ideal;
    {
      nb::gil_scoped_release release;
      s = tension_margin(model, C, opt);
      if (s.ok) ideal = ideal_margin(model, C);
    }
    if (!s.ok) throw InputError(s.status);
    r.solution = describe_ik(model, C, s.q, "ipopt min-max + gauss-newton");
    r.margin = margin_dict(s, ideal, tension, T);
    return r;
  }
  {
    nb::gil_scoped_release release;
    r.solution = solve_ik(model, C);  // PoseOutsideWorkspace: InputError (module.cpp)
  }
  return r;
}

IkEnumeration ik_all(const Robot& robot, const std::vector<double>& numbers, std::optional<double> T_in,
                     double lmax, int threads) {
  const std::vector<double> pose = pose_of(robot, numbers);
  const CdprModel model = model_at(robot, pose);
  IkEnumerationOptions opt;
  opt.L_max = lmax;
  opt.threads = threads;
  double T;
  try {
    check_enumeration(robot, model, opt);
    T = tension_limit(robot, T_in);
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
  nb::gil_scoped_release release;
  try {
    return enumerate_ik(model, Eigen::Vector3d(pose[0], pose[1], pose[2]), T, opt);
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
}

// (count, 18, 2): interval boxes as [lo, hi] pairs.
template <class Box>
Array<double> boxes(const std::vector<const Box*>& bs) {
  std::vector<double> flat;
  for (const Box* b : bs)
    for (const Interval& x : *b) flat.insert(flat.end(), {x.lo(), x.hi()});
  return to_numpy(std::move(flat), {bs.size(), 18, 2});
}

}  // namespace

void bind_ik(nb::module_& m) {
  nb::class_<IkResult>(m, "IkSolution",
                       "One floating-point IK solution at a pose (not certified). q[i] = (Fx_i, Fz_i, L0_i) of "
                       "cable i + 1 [N, N, m]. For more than 6 cables the solution that minimises the largest "
                       "tension, with that tension margin in `margin`.")
      .def_prop_ro("pose", [](const IkResult& r) {
        const auto& p = r.solution.position;
        return to_numpy(std::vector<double>{p.x(), p.y(), p.z()}, {3});
      }, "(3,): the platform position [m]", nb::rv_policy::automatic)
      .def_prop_ro("q", [](const IkResult& r) { return to_numpy(r.solution.q, {r.solution.q.size() / 3, 3}); },
                   "(n, 3): Fx, Fz [N] and the unstrained length L0 [m] of each cable", nb::rv_policy::automatic)
      .def_prop_ro("tension_B", [](const IkResult& r) {
        std::vector<double> t;
        for (const auto& c : r.solution.cables) t.push_back(c.tension_B);
        return to_numpy(std::move(t), {r.solution.cables.size()});
      }, "(n,): tension at the platform end B, sqrt(H_i) [N]", nb::rv_policy::automatic)
      .def_prop_ro("tension_A", [](const IkResult& r) {
        std::vector<double> t;
        for (const auto& c : r.solution.cables) t.push_back(c.tension_A);
        return to_numpy(std::move(t), {r.solution.cables.size()});
      }, "(n,): tension at the winch end A, the largest along the cable [N]", nb::rv_policy::automatic)
      .def_prop_ro("lowest_z", [](const IkResult& r) {
        std::vector<double> t;
        for (const auto& c : r.solution.cables) t.push_back(c.lowest_z);
        return to_numpy(std::move(t), {r.solution.cables.size()});
      }, "(n,): world altitude of each cable's lowest point [m]", nb::rv_policy::automatic)
      .def_prop_ro("residual", [](const IkResult& r) { return r.solution.residual; },
                   "|f|_inf of the scaled IK residuals")
      .def_prop_ro("residual_cables", [](const IkResult& r) { return r.solution.residual_cables; }, "[m]")
      .def_prop_ro("residual_equilibrium", [](const IkResult& r) { return r.solution.residual_equilibrium; },
                   "of the platform's weight")
      .def_prop_ro("method", [](const IkResult& r) { return r.solution.method; })
      .def_ro("margin", &IkResult::margin,
              "n > 6: dict(tension, value, active, multipliers, tensions, T, distance_to_T, inside, residual, "
              "iterations, ideal); None for 6 cables");

  m.def("ik", &ik, nb::arg("robot"), nb::arg("pose"), nb::kw_only(), nb::arg("T") = nb::none(),
        nb::arg("tension") = "B",
        "The floating-point IK at pose (x, y, z) or (x, y, z, roll, pitch, yaw) [m, deg] (the slice's "
        "orientation when 3 numbers), as `catena ik`. For more than 6 cables the min-max tension solution and "
        "its margin at B (tension='B', the paper's) or A, compared with T (default: the robot file's). "
        "A pose outside the workspace, or bad input, raises catena.InputError.");

  nb::class_<IkEnumeration>(m, "IkEnumeration",
                            "Every IK solution of a 6-cable robot at a pose, certified (robots/ik_enumeration.hpp): "
                            "every solution with Fx in (0, T], H <= T^2 and L0 <= L_max lies in one of `boxes`. A "
                            "box with certified True holds exactly one solution, proven by Krawczyk in "
                            "outward-rounded intervals, and it is admissible; an undecided box (certified False) "
                            "may hold solutions, and `reasons` says why it was not decided.")
      .def_prop_ro("q", [](const IkEnumeration& e) {
        std::vector<double> flat;
        for (const auto& s : e.solutions) flat.insert(flat.end(), s.q.begin(), s.q.end());
        return to_numpy(std::move(flat), {e.solutions.size(), 6, 3});
      }, "(k, 6, 3): the Newton point of each certified box, Fx, Fz, L0 per cable", nb::rv_policy::automatic)
      .def_prop_ro("boxes", [](const IkEnumeration& e) {
        std::vector<const std::array<Interval, 18>*> bs;
        for (const auto& s : e.solutions) bs.push_back(&s.box);
        for (const auto& u : e.undecided) bs.push_back(&u.box);
        return boxes(bs);
      }, "(k + u, 18, 2): [lo, hi] of the 18 unknowns (Fx_i, Fz_i, L0_i), the k certified boxes first", nb::rv_policy::automatic)
      .def_prop_ro("certified", [](const IkEnumeration& e) {
        std::vector<char> f(e.solutions.size(), 1);
        f.resize(e.solutions.size() + e.undecided.size(), 0);
        return to_numpy_bool(f);
      }, "(k + u,): True for a box proven to hold exactly one admissible solution", nb::rv_policy::automatic)
      .def_prop_ro("reasons", [](const IkEnumeration& e) {
        std::vector<std::string> r(e.solutions.size());
        for (const auto& u : e.undecided) r.push_back(u.reason);
        return r;
      }, "per box: '' when certified, else why it is undecided")
      .def_prop_ro("width", [](const IkEnumeration& e) {
        std::vector<double> w;
        for (const auto& s : e.solutions) w.push_back(s.width);
        return to_numpy(std::move(w), {e.solutions.size()});
      }, "(k,): largest width of each certified box", nb::rv_policy::automatic)
      .def_prop_ro("stats", [](const IkEnumeration& e) {
        nb::dict d;
        d["boxes"] = e.stats.boxes;
        d["pieces"] = e.stats.pieces;
        d["candidates"] = e.stats.candidates;
        d["charts"] = e.stats.charts;
        d["seconds"] = e.stats.seconds;
        d["seconds_curves"] = e.stats.seconds_curves;
        d["truncated"] = e.stats.truncated;
        return d;
      });

  m.def("ik_all", &ik_all, nb::arg("robot"), nb::arg("pose"), nb::kw_only(), nb::arg("T") = nb::none(),
        nb::arg("lmax") = 100.0, nb::arg("threads") = 1,
        "Every IK solution at the pose, certified (`catena ik --all`): a 6-cable robot, tensions <= T (default: the "
        "robot file's), unstrained lengths <= lmax [m]. The GIL is released while it runs.");
}

}  // namespace catena::python
