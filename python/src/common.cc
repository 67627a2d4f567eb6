#include <cmath>

#include "bindings.h"
#include "planner/common/error.h"

namespace manitour::python {

py::object ToPython(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null:
      return py::none();
    case nlohmann::json::value_t::boolean:
      return py::bool_(j.get<bool>());
    case nlohmann::json::value_t::number_integer:
      return py::int_(j.get<int64_t>());
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(j.get<uint64_t>());
    case nlohmann::json::value_t::number_float:
      return py::float_(j.get<double>());
    case nlohmann::json::value_t::string:
      return py::str(j.get<std::string>());
    case nlohmann::json::value_t::array: {
      py::list l;
      for (const auto& e : j) l.append(ToPython(e));
      return std::move(l);
    }
    case nlohmann::json::value_t::object: {
      py::dict d;
      for (auto it = j.begin(); it != j.end(); ++it) d[py::str(it.key())] = ToPython(it.value());
      return std::move(d);
    }
    default:
      return py::none();
  }
}

py::array_t<int> IntArray(const std::vector<int>& v) {
  py::array_t<int> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

std::vector<double> ToDoubles(const py::handle& obj, int n, const std::string& what) {
  py::array_t<double, py::array::c_style | py::array::forcecast> a;
  try {
    a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(obj);
  } catch (const py::error_already_set&) {
  }
  if (!a || a.ndim() != 1) {
    throw InputError(what + ": expected a 1-D array of numbers" +
                     (n >= 0 ? " of " + std::to_string(n) + " values" : std::string()));
  }
  if (n >= 0 && a.size() != n) {
    throw InputError(what + ": expected " + std::to_string(n) + " values, found " +
                     std::to_string(a.size()));
  }
  std::vector<double> v(a.data(), a.data() + a.size());
  for (size_t i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) {
      throw InputError(what + "[" + std::to_string(i) + "]: expected a finite number, found " +
                       std::to_string(v[i]));
    }
  }
  return v;
}

PythonInterrupt::PythonInterrupt() : state_(std::make_shared<State>()) {}

PythonInterrupt::~PythonInterrupt() {
  // Held with the GIL (the object lives in a bound function's frame).
  Py_XDECREF(state_->type);
  Py_XDECREF(state_->value);
  Py_XDECREF(state_->traceback);
}

StopCondition PythonInterrupt::Condition(double check_period_s) {
  const auto period_ns = static_cast<int64_t>(check_period_s * 1e9);
  std::shared_ptr<State> state = state_;
  return StopCondition::OnCallback([state, period_ns]() {
    if (state->raised.load(std::memory_order_relaxed)) return true;
    const int64_t now = std::chrono::duration_cast<std::chrono::nanoseconds>(
                            std::chrono::steady_clock::now().time_since_epoch())
                            .count();
    int64_t last = state->last_check_ns.load(std::memory_order_relaxed);
    if (now - last < period_ns) return false;
    if (!state->last_check_ns.compare_exchange_strong(last, now)) return false;  // another thread
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) {
      std::lock_guard<std::mutex> lock(state->mutex);
      if (!state->raised.load()) {
        PyErr_Fetch(&state->type, &state->value, &state->traceback);
        state->raised.store(true);
      } else {
        PyErr_Clear();
      }
    }
    return state->raised.load();
  });
}

void PythonInterrupt::StorePending() {
  std::lock_guard<std::mutex> lock(state_->mutex);
  if (!state_->raised.load()) {
    PyErr_Fetch(&state_->type, &state_->value, &state_->traceback);
    state_->raised.store(true);
  } else {
    PyErr_Clear();
  }
}

void PythonInterrupt::RethrowIfRaised() {
  std::lock_guard<std::mutex> lock(state_->mutex);
  if (!state_->raised.load() || state_->type == nullptr) return;
  PyErr_Restore(state_->type, state_->value, state_->traceback);
  state_->type = state_->value = state_->traceback = nullptr;
  throw py::error_already_set();
}

}  // namespace manitour::python
