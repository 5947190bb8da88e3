#pragma once
// What the module holds for a problem: the framework's Problem (a plugin's, or a Python class's
// in pygmo's protocol) and what a run record says about it.

#include <pybind11/pybind11.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "columba/problem.hpp"
#include "errors.hpp"

namespace columba::python {

namespace py = pybind11;

struct ProblemHandle {
  std::shared_ptr<const Problem> problem;
  std::string name;  // the plugin's name in the registry, or the Python problem's get_name()
  nlohmann::json options = nlohmann::json::object();  // as given; a Python problem's layout
  bool is_plugin = true;
  // Where a Python callback's exception waits while a run unwinds (errors.hpp); the Python
  // problem's own for a Python problem.
  std::shared_ptr<PendingPythonError> errors = std::make_shared<PendingPythonError>();
};

// A plugin problem by name, with options given as Python values.
ProblemHandle plugin_problem(const std::string& name, const py::dict& options);
// A pygmo-style object; c_tol and penalty as fitness_layout.hpp has them.
ProblemHandle python_problem(py::object udp, py::handle c_tol, double penalty);
// What run() and AskTell accept as a problem: a columba.Problem, a plugin's name, or a
// pygmo-style object (with pygmo's c_tol 0 and the default penalty).
ProblemHandle problem_from(py::handle problem);

// The L1 penalty weight of a Python problem's constraints, unless one is given: the bundled
// constrained problems' default.
inline constexpr double kDefaultPenalty = 1e6;

}  // namespace columba::python
