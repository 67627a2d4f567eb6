#pragma once
// Shared pieces of the manitour Python module: the per-area Bind* functions that module.cc calls,
// numpy conversions, JSON → Python objects, and the stop condition that turns Ctrl-C (or an
// exception in a Python callback) into an early return of a long C++ call.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "planner/common/stop_condition.h"

namespace manitour::python {

namespace py = pybind11;

void BindScene(py::module_& m);
void BindPlan(py::module_& m);
void BindReplay(py::module_& m);
void BindGtsp(py::module_& m);
void BindIk(py::module_& m);
void BindMetrics(py::module_& m);

/// A JSON value as the Python object json.loads would give (dict, list, float, …).
py::object ToPython(const nlohmann::json& j);

/// An int vector as a 1-D numpy array (a copy).
py::array_t<int> IntArray(const std::vector<int>& v);

/// A numpy array or sequence of numbers as a vector of `n` doubles (any n when n < 0).
/// @throws InputError naming `what` for another size or a non-finite value.
std::vector<double> ToDoubles(const py::handle& obj, int n, const std::string& what);

/// Collects a Python exception raised while a long call ran without the GIL — KeyboardInterrupt
/// from PyErr_CheckSignals (Ctrl-C) or an exception thrown by a progress callback — and stops the
/// call. Create it and Condition() with the GIL held; after the call returns (GIL held again)
/// RethrowIfRaised() raises the stored exception in Python.
class PythonInterrupt {
 public:
  PythonInterrupt();
  ~PythonInterrupt();
  PythonInterrupt(const PythonInterrupt&) = delete;
  PythonInterrupt& operator=(const PythonInterrupt&) = delete;

  /// Fires once an exception is stored; at most every `check_period_s` it briefly takes the GIL and
  /// calls PyErr_CheckSignals (signals reach only Python's main thread; elsewhere this is cheap).
  StopCondition Condition(double check_period_s = 0.05);

  /// Stores the pending Python exception (call with the GIL held, after a callback raised). The
  /// first one wins.
  void StorePending();
  bool raised() const { return state_->raised.load(); }

  /// With the GIL held: raises the stored exception, if any, as py::error_already_set.
  void RethrowIfRaised();

 private:
  struct State {
    std::atomic<bool> raised{false};
    std::atomic<int64_t> last_check_ns{0};
    std::mutex mutex;
    PyObject* type = nullptr;
    PyObject* value = nullptr;
    PyObject* traceback = nullptr;
  };
  std::shared_ptr<State> state_;
};

}  // namespace manitour::python
