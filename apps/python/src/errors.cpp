#include "errors.hpp"

#include "columba/error.hpp"

namespace columba::python {

void bind_errors(py::module_& module) {
  static py::exception<Error> usage(module, "UsageError", PyExc_ValueError);
  static py::exception<Error> failure(module, "RunError", PyExc_RuntimeError);
  usage.doc() =
      "Something asked for is invalid: an unknown plugin or option, a bad value, a malformed "
      "file (the CLI's exit code 2).";
  failure.doc() = "Something went wrong during a run (the CLI's exit code 1).";
  py::register_exception_translator([](std::exception_ptr thrown) {
    try {
      if (thrown) std::rethrow_exception(thrown);
    } catch (const Error& e) {
      PyErr_SetString((e.is_usage() ? usage : failure).ptr(), e.what());
    } catch (const PythonCallbackFailed& e) {
      PyErr_SetString(failure.ptr(), e.what());
    }
  });
}

void PendingPythonError::keep(const py::error_already_set& error) {
  const std::lock_guard lock(mutex_);
  if (error_) return;
  error_ = error;
  pending_.store(true, std::memory_order_release);
}

void PendingPythonError::raise_if_pending() {
  std::optional<py::error_already_set> error;
  {
    const std::lock_guard lock(mutex_);
    error.swap(error_);
    pending_.store(false, std::memory_order_release);
  }
  if (error) throw *error;
}

void PendingPythonError::clear() {
  std::optional<py::error_already_set> error;
  {
    const std::lock_guard lock(mutex_);
    error.swap(error_);
    pending_.store(false, std::memory_order_release);
  }
}

void check_signals(PendingPythonError& errors) {
  if (PyErr_CheckSignals() == 0) return;
  const py::error_already_set error;
  errors.keep(error);
  throw error;
}

}  // namespace columba::python
