// columba.Problem: a plugin's problem by name, or a Python class in pygmo's protocol, evaluated
// directly (outside any run: no budget, no count).

#include <pybind11/stl.h>

#include "bindings.hpp"
#include "columba/batch_form.hpp"
#include "columba/error.hpp"
#include "convert.hpp"
#include "problem_handle.hpp"
#include "python_problem.hpp"

namespace columba::python {

ProblemHandle plugin_problem(const std::string& name, const py::dict& options) {
  ProblemHandle handle;
  handle.options = to_json(options, "problem '" + name + "' options");
  handle.problem = shared_registry().make_problem(name, handle.options);
  handle.name = name;
  return handle;
}

ProblemHandle python_problem(py::object udp, py::handle c_tol, double penalty) {
  const auto problem = make_python_problem(std::move(udp), c_tol, penalty);
  ProblemHandle handle;
  handle.name = problem->name();
  handle.options = problem->layout().to_json();
  handle.is_plugin = false;
  handle.errors = problem->errors();
  handle.problem = problem;
  return handle;
}

ProblemHandle problem_from(py::handle problem) {
  if (py::isinstance<ProblemHandle>(problem)) return problem.cast<ProblemHandle>();
  if (py::isinstance<py::str>(problem)) return plugin_problem(problem.cast<std::string>(), {});
  return python_problem(py::reinterpret_borrow<py::object>(problem), py::none(), kDefaultPenalty);
}

namespace {

ProblemHandle make_handle(py::object what, const py::kwargs& options) {
  if (py::isinstance<py::str>(what)) return plugin_problem(what.cast<std::string>(), options);
  py::object c_tol = py::none();
  double penalty = kDefaultPenalty;
  for (const auto& [key, value] : options) {
    const std::string name = py::str(key);
    if (name == "c_tol") {
      c_tol = py::reinterpret_borrow<py::object>(value);
    } else if (name == "penalty") {
      penalty = value.cast<double>();
    } else {
      throw usage_error("Problem(" +
                        std::string(py::str(py::type::handle_of(what).attr("__name__"))) +
                        "): unknown option '" + name + "'; a Python problem takes c_tol, penalty");
    }
  }
  return python_problem(std::move(what), c_tol, penalty);
}

// A direct call into the problem: a Python exception propagates as it is (and is forgotten by the
// problem, which keeps one only while a run unwinds), a plugin's failure becomes a RunError
// naming the problem.
template <class Call>
auto direct(const ProblemHandle& handle, Call&& call) {
  try {
    return call();
  } catch (const py::error_already_set&) {
    handle.errors->clear();
    throw;
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw Error("problem '" + handle.name + "' failed: " + e.what());
  }
}

Vector point_of(const ProblemHandle& handle, py::handle x) {
  return to_vector(x, "problem '" + handle.name + "': x", handle.problem->dimension());
}

double evaluate(const ProblemHandle& handle, py::handle x) {
  const Vector point = point_of(handle, x);
  return direct(handle, [&] { return handle.problem->evaluate(point); });
}

py::array_t<double> evaluate_batch(const ProblemHandle& handle, py::handle rows) {
  const Problem& problem = *handle.problem;
  const Population points =
      to_population(rows, problem.dimension(), "problem '" + handle.name + "': X");
  Vector costs(points.cols());
  direct(handle, [&] {
    if (const BatchForm* batch = batch_form(problem)) {
      batch->evaluate_batch(points, costs);
    } else {
      for (Eigen::Index j = 0; j < points.cols(); ++j) costs[j] = problem.evaluate(points.col(j));
    }
    return 0;
  });
  return to_numpy(costs);
}

py::array_t<double> gradient(const ProblemHandle& handle, py::handle x) {
  if (!handle.problem->has_gradient())
    throw usage_error("problem '" + handle.name + "' has no gradient");
  const Vector point = point_of(handle, x);
  Vector g(point.size());
  direct(handle, [&] { return handle.problem->evaluate_with_gradient(point, g); });
  return to_numpy(g);
}

py::object report(const ProblemHandle& handle, py::handle x) {
  const Vector point = point_of(handle, x);
  return to_python(direct(handle, [&] { return handle.problem->report(point); }));
}

py::object udp_of(const ProblemHandle& handle) {
  const auto* problem = dynamic_cast<const PythonProblem*>(handle.problem.get());
  return problem != nullptr ? problem->udp() : py::object(py::none());
}

std::string repr(const ProblemHandle& handle) {
  return "columba.Problem('" + handle.name + "': " + handle.problem->extra_info() + ", dimension " +
         std::to_string(handle.problem->dimension()) + ")";
}

}  // namespace

void bind_problem(py::module_& module) {
  py::class_<ProblemHandle>(module, "Problem", R"(A problem: a plugin's by name, or a Python class.

Problem(name, **options)       a problem plugin ("uav_path", map="map1"), options as
                               `columba plugins show NAME` lists them
Problem(udp, c_tol=0, penalty=1e6)
                               a class in pygmo's user-defined-problem protocol: fitness(x),
                               get_bounds(), optionally get_nec(), get_nic(), gradient(x),
                               batch_fitness(dvs), get_name(), get_extra_info())")
      .def(py::init(&make_handle), py::arg("problem"))
      .def_property_readonly("name", [](const ProblemHandle& h) { return h.name; })
      .def_property_readonly("extra_info",
                             [](const ProblemHandle& h) { return h.problem->extra_info(); })
      .def_property_readonly("dimension",
                             [](const ProblemHandle& h) { return h.problem->dimension(); })
      .def_property_readonly(
          "bounds",
          [](const ProblemHandle& h) {
            return py::make_tuple(to_numpy(h.problem->bounds().lower),
                                  to_numpy(h.problem->bounds().upper));
          },
          "(lower, upper), two numpy arrays")
      .def_property_readonly("has_gradient",
                             [](const ProblemHandle& h) { return h.problem->has_gradient(); })
      .def_property_readonly("constraint_count",
                             [](const ProblemHandle& h) {
                               return h.problem->has_constraints() ? h.problem->constraint_count()
                                                                   : Eigen::Index{0};
                             })
      .def_property_readonly("best_known_cost",
                             [](const ProblemHandle& h) { return h.problem->best_known_cost(); })
      .def_property_readonly("udp", &udp_of, "The Python object of a Python problem, else None")
      .def("evaluate", &evaluate, py::arg("x"), "The cost at x (a 1-D array)")
      .def("evaluate_batch", &evaluate_batch, py::arg("X"),
           "The costs of the rows of X (N x dimension), one batch_fitness() call when offered")
      .def("gradient", &gradient, py::arg("x"), "The gradient of the cost at x")
      .def("report", &report, py::arg("x"), "The problem's report of x, as a dict")
      .def("__repr__", &repr);
}

}  // namespace columba::python
