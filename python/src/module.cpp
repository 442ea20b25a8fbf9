// catena._catena: the C++ library seen from Python (the package catena re-exports it).
#include "catena/interval/selftest.hpp"
#include "catena/robots/ik.hpp"
#include "catena/robots/robot.hpp"
#include "catena/verify/verify.hpp"
#include "common.hpp"

namespace nb = nanobind;
using namespace catena::python;

NB_MODULE(_catena, m) {
  m.doc() = "catena: certified cross-sections of the workspace of suspended cable-driven parallel robots "
            "with sagging cables (the C++ library; use the package catena).";
  // Like the command, the module refuses to run on a build whose outward rounding does not round outward.
  if (const std::string failure = catena::rounding_self_test(); !failure.empty())
    throw std::runtime_error("catena: rounding self-test failed: " + failure);

  static nb::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  input_error.doc() = "Bad input (a robot file or dict, a pose, an option, a report): the one-line message "
                      "that the catena command prints after 'catena: error: '.";
  nb::register_exception_translator([](const std::exception_ptr& p, void*) {
    try {
      std::rethrow_exception(p);
    } catch (const catena::RobotFileError& e) {
      PyErr_SetString(input_error.ptr(), e.what());
    } catch (const catena::verify::InputError& e) {
      PyErr_SetString(input_error.ptr(), e.what());
    } catch (const catena::PoseOutsideWorkspace& e) {
      PyErr_SetString(input_error.ptr(), e.what());
    }
  });

  bind_robot(m);
  bind_ik(m);
  bind_report(m);
  bind_trace(m);
  bind_verify(m);
  bind_paving(m);
}
