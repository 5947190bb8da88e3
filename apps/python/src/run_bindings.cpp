// columba._run: one problem, one solver or pipeline, one seed, as `columba run` runs it, returning
// the record `columba run --json` writes (the package's Result is built from it).

#include "bindings.hpp"
#include "columba/observer.hpp"
#include "columba/pipeline.hpp"
#include "columba/record.hpp"
#include "columba/thread_pool.hpp"
#include "convert.hpp"
#include "errors.hpp"
#include "problem_handle.hpp"
#include "run_spec.hpp"

namespace columba::python {

namespace {

// Ctrl-C during a run of a plugin's problem, which never calls Python: the signal is checked
// after every iteration, on the thread that runs the solver (the caller's, where Python runs
// its signal handlers).
class SignalWatch final : public Observer {
 public:
  explicit SignalWatch(PendingPythonError& errors) : errors_(errors) {}
  bool on_iteration(const TraceRow&) override {
    const py::gil_scoped_acquire gil;
    check_signals(errors_);
    return true;
  }

 private:
  PendingPythonError& errors_;
};

// Clears the problem's kept exception however the run ends, so that a later call starts afresh.
struct ClearOnExit {
  PendingPythonError& errors;
  ~ClearOnExit() { errors.clear(); }
};

py::object run(py::handle problem, py::handle solver, py::handle seed, py::handle budget_evals,
               py::handle budget_seconds, int threads, py::handle options, py::handle start) {
  const ProblemHandle handle = problem_from(problem);
  RunDescription description{handle.name, handle.options, pipeline_of(solver, options),
                             seed_of(seed), budget_of(budget_evals, budget_seconds)};
  description.problem_is_plugin = handle.is_plugin;
  const std::vector<Vector> points = start_of(start, handle.problem->dimension());
  const Registry& registry = shared_registry();
  ThreadPool pool(threads);
  description.threads = pool.size();
  PendingPythonError& errors = *handle.errors;
  errors.clear();
  const ClearOnExit clear{errors};
  SignalWatch watch(errors);
  const RunSettings settings{description.seed, description.budget, &pool, {&watch}, false};
  const PipelineResult out = without_gil(errors, [&] {
    return run_pipeline(registry, *handle.problem, description.pipeline, settings, points);
  });
  return to_python(make_run_record(registry, *handle.problem, description, out));
}

}  // namespace

void bind_run(py::module_& module) {
  module.def("_run", &run, py::arg("problem"), py::arg("solver"), py::arg("seed"),
             py::arg("budget_evals"), py::arg("budget_seconds"), py::arg("threads"),
             py::arg("options"), py::arg("start"),
             "The record of one run, as `columba run --json` writes it (see columba.run)");
}

}  // namespace columba::python
