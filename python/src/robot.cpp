// catena.Robot: a robot file read and validated (robots/robot.hpp), in SI units.
#include <nanobind/stl/filesystem.h>
#include <nanobind/stl/string.h>

#include "catena/robots/request.hpp"
#include "catena/robots/robot.hpp"
#include "catena/robots/robot_json.hpp"
#include "common.hpp"

namespace catena::python {

namespace {
// A Python robot description (dicts, lists, numbers, strings) as the JSON document a robot file
// would hold; NaN and infinities stay numbers, so that the robot file's checks name them.
nlohmann::json to_json(nb::handle h, const std::string& name) {
  if (h.is_none()) return nullptr;
  if (PyBool_Check(h.ptr())) return nb::cast<bool>(h);
  if (PyLong_Check(h.ptr())) {
    try {
      return nb::cast<long long>(h);
    } catch (const std::exception&) {
      return nb::cast<double>(nb::float_(h));
    }
  }
  if (PyFloat_Check(h.ptr())) return nb::cast<double>(h);
  if (PyUnicode_Check(h.ptr())) return nb::cast<std::string>(h);
  if (PyDict_Check(h.ptr())) {
    nlohmann::json out = nlohmann::json::object();
    for (auto [k, v] : nb::borrow<nb::dict>(h)) {
      if (!PyUnicode_Check(k.ptr())) throw InputError(name + ": a key that is not a string: " + nb::cast<std::string>(nb::repr(k)));
      out[nb::cast<std::string>(k)] = to_json(v, name);
    }
    return out;
  }
  if (PyList_Check(h.ptr()) || PyTuple_Check(h.ptr())) {
    nlohmann::json out = nlohmann::json::array();
    for (nb::handle v : h) out.push_back(to_json(v, name));
    return out;
  }
  if (nb::hasattr(h, "tolist")) return to_json(h.attr("tolist")(), name);  // numpy arrays and scalars
  throw InputError(name + ": " + nb::cast<std::string>(nb::repr(h)) + " cannot be part of a robot file");
}

Array<double> points(const std::vector<Eigen::Vector3d>& p) {
  std::vector<double> flat;
  for (const auto& v : p) flat.insert(flat.end(), {v.x(), v.y(), v.z()});
  return to_numpy(std::move(flat), {p.size(), 3});
}
}  // namespace

void bind_robot(nb::module_& m) {
  nb::class_<Robot>(m, "Robot",
                    "A robot as its robot file describes it (docs/robot-file.md), in metres, newtons and "
                    "kilograms. Made by catena.load_robot (a file or a shipped robot's name) or "
                    "catena.robot_from_dict.")
      .def_ro("name", &Robot::name)
      .def_prop_ro("file", [](const Robot& r) { return r.file.string(); }, "where it was read from ('' for a dict)")
      .def_prop_ro("cables", &Robot::n, "number of cables n")
      .def_prop_ro("anchors", [](const Robot& r) { return points(r.A); },
                   "(n, 3): the winch output points A_i, world frame [m]", nb::rv_policy::automatic)
      .def_prop_ro("attachments", [](const Robot& r) { return points(r.b); },
                   "(n, 3): the platform attachment points b_i, platform frame [m]", nb::rv_policy::automatic)
      .def_ro("mass", &Robot::mass, "platform mass [kg]")
      .def_ro("g", &Robot::g, "[m/s^2]")
      .def_ro("tension_limit", &Robot::tension_limit, "the default tension limit T [N]")
      .def_prop_ro("slice", [](const Robot& r) {
            nb::dict d;
            d["z"] = r.slice.z;
            d["rpy"] = nb::make_tuple(r.slice.rpy.x(), r.slice.rpy.y(), r.slice.rpy.z());
            d["start"] = nb::make_tuple(r.slice.start.x(), r.slice.start.y());
            d["L_max"] = std::isfinite(r.slice.L_max) ? nb::cast(r.slice.L_max) : nb::none();
            d["h_min"] = std::isfinite(r.slice.h_min) ? nb::cast(r.slice.h_min) : nb::none();
            return d;
          },
          "the default slice: z [m], rpy (roll, pitch, yaw) [rad], start (x, y) [m], L_max, h_min (None: no limit)")
      .def("__repr__", [](const Robot& r) {
        return "<catena.Robot " + r.name + ", " + std::to_string(r.n()) + " cables>";
      });

  m.def("_load_robot", [](const std::string& arg, const std::filesystem::path& dir) {
        std::filesystem::path file;
        try {
          file = resolve_robot(arg, dir);
        } catch (const std::invalid_argument& e) {
          throw InputError(e.what());
        }
        return load_robot(file);
      },
      nb::arg("name_or_path"), nb::arg("robots_dir"));
  m.def("robot_from_dict", [](nb::dict d, const std::string& name) { return robot_from_json(to_json(d, name), name); },
        nb::arg("description"), nb::arg("name") = "<dict>",
        "A robot from a dict laid out as a robot file (docs/robot-file.md; json.load of one gives it). "
        "Every field is checked as in a file: catena.InputError '<name>: <field>: <problem>'.");
}

}  // namespace catena::python
