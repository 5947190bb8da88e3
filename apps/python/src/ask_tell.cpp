// columba._AskTell: any solver or pipeline driven from outside, for objectives that cannot be
// called from inside (a simulator, a lab). The run is the one columba.run() would make (the same
// pipeline, seeds, evaluator and budget) on a thread of its own, whose problem hands every
// evaluation to the caller (asked_problem.hpp, handoff.hpp): on a problem that could be called
// directly, telling its values gives run()'s answer bit for bit.

#include <memory>
#include <optional>
#include <thread>

#include "asked_problem.hpp"
#include "bindings.hpp"
#include "columba/error.hpp"
#include "columba/pipeline.hpp"
#include "columba/record.hpp"
#include "convert.hpp"
#include "problem_handle.hpp"
#include "python_problem.hpp"
#include "run_spec.hpp"

namespace columba::python {

namespace {

// A Python problem's constraint layout; a plugin's values are its cost alone.
FitnessLayout layout_of(const ProblemHandle& handle) {
  if (const auto* python = dynamic_cast<const PythonProblem*>(handle.problem.get()))
    return python->layout();
  return {};
}

class AskTell {
 public:
  AskTell(py::handle solver, py::handle problem, py::handle seed, py::handle budget_evals,
          py::handle options)
      : given_(problem_from(problem)),
        description_{given_.name, given_.options, pipeline_of(solver, options), seed_of(seed),
                     budget_of(budget_evals, py::none())},
        problem_(*given_.problem, layout_of(given_), handoff_) {
    description_.problem_is_plugin = given_.is_plugin;
    const Registry& registry = shared_registry();
    thread_ = std::thread([this, &registry] { solve(registry); });
    wait_for_solver();
  }

  ~AskTell() {
    handoff_.cancel();
    if (thread_.joinable()) {
      const py::gil_scoped_release release;
      thread_.join();
    }
  }

  AskTell(const AskTell&) = delete;
  AskTell& operator=(const AskTell&) = delete;

  bool done() const { return handoff_.finished(); }

  py::array_t<double> ask() const {
    if (done()) throw usage_error("ask(): the run is over (done is True); call result()");
    return to_rows(handoff_.asked());
  }

  void tell(py::handle rows, py::handle f, py::handle constraints) {
    if (done()) throw usage_error("tell(): the run is over (done is True); call result()");
    handoff_.answer(told_values(rows, f, constraints));
    wait_for_solver();
  }

  py::object result() {
    if (!done())
      throw usage_error("result(): the run is not over; ask() and tell() until done is True");
    if (const auto error = handoff_.error()) std::rethrow_exception(error);
    return to_python(make_run_record(shared_registry(), problem_, description_, *out_));
  }

 private:
  void solve(const Registry& registry) {
    try {
      const RunSettings settings{description_.seed, description_.budget, nullptr, {}, false};
      out_ = run_pipeline(registry, problem_, description_.pipeline, settings);
      handoff_.finish(nullptr);
    } catch (...) {
      handoff_.finish(std::current_exception());
    }
  }

  // Until the solver asks again or its run is over; a run that failed raises its error here.
  void wait_for_solver() {
    {
      const py::gil_scoped_release release;
      handoff_.wait();
    }
    if (!done()) return;
    thread_.join();
    if (const auto error = handoff_.error()) std::rethrow_exception(error);
  }

  // The values of the asked points, one column each: f, then the constraints in pygmo's order.
  Eigen::MatrixXd told_values(py::handle rows, py::handle f, py::handle constraints) const {
    const Population asked = handoff_.asked();
    const Eigen::Index n = asked.cols(), m = problem_.layout().constraint_count();
    const Population points = to_population(rows, asked.rows(), "tell(): X");
    if (points.cols() != n || points != asked)
      throw usage_error("tell(): X is not the batch ask() returned (" + std::to_string(n) +
                        " points); tell the values of exactly those points, in that order");
    Eigen::MatrixXd values(1 + m, n);
    values.row(0) = to_vector(f, "tell(): f (one value per point)", n).transpose();
    if (m == 0 && !constraints.is_none())
      throw usage_error("tell(): problem '" + given_.name + "' has no constraints; give f alone");
    if (m > 0) {
      if (constraints.is_none())
        throw usage_error("tell(): problem '" + given_.name + "' has " + std::to_string(m) +
                          " constraints; give their values too (N x " + std::to_string(m) +
                          ", equalities first, as pygmo orders them)");
      values.bottomRows(m) = to_population(constraints, m, "tell(): constraints");
    }
    return values;
  }

  ProblemHandle given_;
  RunDescription description_;
  Handoff handoff_;
  AskedProblem problem_;
  std::optional<PipelineResult> out_;
  std::thread thread_;
};

}  // namespace

void bind_ask_tell(py::module_& module) {
  py::class_<AskTell>(module, "_AskTell")
      .def(py::init<py::handle, py::handle, py::handle, py::handle, py::handle>(),
           py::arg("solver"), py::arg("problem"), py::arg("seed"), py::arg("budget_evals"),
           py::arg("options"))
      .def_property_readonly("done", &AskTell::done)
      .def("ask", &AskTell::ask)
      .def("tell", &AskTell::tell, py::arg("X"), py::arg("f"), py::arg("constraints") = py::none())
      .def("result", &AskTell::result);
}

}  // namespace columba::python
