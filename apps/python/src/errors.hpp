#pragma once
// Errors between Python and the framework.
//
// The framework's Error surfaces as columba.UsageError (a ValueError) when it is a usage error and
// as columba.RunError (a RuntimeError) otherwise, with the framework's message. An exception
// raised by Python code the framework calls during a run (a problem's fitness, or
// KeyboardInterrupt from Ctrl-C) must reach the caller unchanged, but on its way out it crosses
// the evaluator, the thread pool and the solver, which rewrap what they catch; so the callback
// keeps the first such exception in a PendingPythonError and the run, once unwound, raises that
// one instead of what reached it.

#include <pybind11/pybind11.h>

#include <atomic>
#include <mutex>
#include <optional>
#include <stdexcept>

namespace columba::python {

namespace py = pybind11;

void bind_errors(py::module_& module);

class PendingPythonError {
 public:
  // Keeps `error` unless one is kept already (the first one is what stopped the run).
  void keep(const py::error_already_set& error);
  bool pending() const { return pending_.load(std::memory_order_acquire); }
  // With the GIL held: raises the kept exception, if any, and forgets it.
  void raise_if_pending();
  void clear();

 private:
  std::mutex mutex_;
  std::atomic<bool> pending_{false};
  std::optional<py::error_already_set> error_;
};

// What a callback throws when an earlier one has raised already, to unwind the run quickly
// without calling Python again.
class PythonCallbackFailed : public std::runtime_error {
 public:
  PythonCallbackFailed() : std::runtime_error("stopped: a Python callback raised an exception") {}
};

// Checks for a signal (Ctrl-C) with the GIL held; when its handler raises, keeps the exception
// and throws it.
void check_signals(PendingPythonError& errors);

// Runs `run` with the GIL released; whatever it throws, the exception kept in `errors` (if any)
// is raised in its place.
template <class Run>
auto without_gil(PendingPythonError& errors, Run&& run) {
  try {
    const py::gil_scoped_release release;
    return run();
  } catch (...) {
    errors.raise_if_pending();
    throw;
  }
}

}  // namespace columba::python
