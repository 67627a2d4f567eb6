// The `manitour._manitour` extension module (issue 13); `import manitour` re-exports it
// (python/manitour/__init__.py). Units are SI throughout (m, rad, s); quaternions are (w, x, y, z).
#include "bindings.h"
#include "planner/common/error.h"

PYBIND11_MODULE(_manitour, m) {
  namespace py = pybind11;
  using namespace manitour::python;
  m.doc() =
      "manitour: task sequencing for a mobile manipulator (TIAGo): scenes, plans (GTSP over IK "
      "configurations), MuJoCo replays, the GTSP solver, IK and the C-space / T-space metrics. "
      "Units are SI (m, rad, s); quaternions are (w, x, y, z); vectors and matrices are numpy "
      "arrays.";
  m.attr("__version__") = MANITOUR_VERSION;

  // Bad input (a file, a field, an option) is ValueError with the command line's one-line message.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const manitour::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });

  BindScene(m);
  BindPlan(m);
  BindReplay(m);
  auto gtsp = m.def_submodule("gtsp", "The native GTSP solver and GTSP-LIB files.");
  BindGtsp(gtsp);
  auto ik =
      m.def_submodule("ik", "Inverse kinematics of the scene's robot (fixed-base and whole-body).");
  BindIk(ik);
  BindMetrics(m);
}
