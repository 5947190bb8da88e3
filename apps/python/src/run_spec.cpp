#include "run_spec.hpp"

#include <cmath>
#include <limits>

#include "columba/error.hpp"
#include "columba/internal/text_file.hpp"
#include "columba/json_text.hpp"
#include "convert.hpp"

namespace columba::python {

namespace {

PipelineSpec pipeline_file(const std::string& path) {
  return pipeline_from_json(parse_json(read_text(path), path), path);
}

bool is_path_like(py::handle value) {
  return py::isinstance(value, py::module_::import("os").attr("PathLike"));
}

}  // namespace

PipelineSpec pipeline_of(py::handle solver, py::handle options) {
  PipelineSpec spec;
  if (is_path_like(solver)) {
    spec = pipeline_file(py::str(py::module_::import("os").attr("fspath")(solver)));
  } else if (py::isinstance<py::str>(solver)) {
    const std::string text = solver.cast<std::string>();
    const bool file = text.size() > 5 && text.compare(text.size() - 5, 5, ".json") == 0;
    spec = file ? pipeline_file(text) : parse_pipeline(text);
  } else if (py::isinstance<py::list>(solver) || py::isinstance<py::dict>(solver)) {
    spec = pipeline_from_json(to_json(solver, "solver"), "solver");
  } else {
    throw usage_error(
        "solver: give a solver name, a pipeline \"aoqpio -> nlopt:LN_BOBYQA\", a pipeline file "
        "(.json) or the pipeline's JSON form as lists and dicts; got a " +
        std::string(py::str(py::type::handle_of(solver).attr("__name__"))));
  }
  if (!options.is_none()) apply_stage_options(spec, to_json(options, "options"));
  return spec;
}

std::uint64_t seed_of(py::handle seed) {
  const std::string text = py::str(seed);
  const bool integer = py::isinstance<py::int_>(seed) && !py::isinstance<py::bool_>(seed);
  if (!integer || seed < py::int_(0) || seed > py::int_(std::numeric_limits<std::uint64_t>::max()))
    throw usage_error("seed: '" + text + "' is not an integer in [0, 18446744073709551615]");
  return seed.cast<std::uint64_t>();
}

Budget budget_of(py::handle evaluations, py::handle seconds) {
  Budget budget;
  if (!evaluations.is_none()) {
    const bool integer =
        py::isinstance<py::int_>(evaluations) && !py::isinstance<py::bool_>(evaluations);
    if (!integer || evaluations < py::int_(1) ||
        evaluations > py::int_(std::numeric_limits<std::int64_t>::max()))
      throw usage_error("budget_evals: must be an integer >= 1 (at most " +
                        std::to_string(std::numeric_limits<std::int64_t>::max()) + "), got " +
                        std::string(py::repr(evaluations)));
    budget.evaluations = evaluations.cast<std::int64_t>();
  }
  if (!seconds.is_none()) {
    const bool number = py::isinstance<py::float_>(seconds) ||
                        (py::isinstance<py::int_>(seconds) && !py::isinstance<py::bool_>(seconds));
    const double value = number ? seconds.cast<double>() : 0.0;
    if (!number || !std::isfinite(value) || value <= 0.0)
      throw usage_error("budget_seconds: must be a finite number > 0, got " +
                        std::string(py::repr(seconds)));
    budget.seconds = value;
  }
  return budget;
}

std::vector<Vector> start_of(py::handle start, Eigen::Index dimension) {
  if (start.is_none()) return {};
  const py::array array = py::array::ensure(start);
  if (array && array.ndim() == 1) return {to_vector(start, "start", dimension)};
  const Population points = to_population(start, dimension, "start");
  std::vector<Vector> out;
  for (Eigen::Index j = 0; j < points.cols(); ++j) out.push_back(points.col(j));
  return out;
}

}  // namespace columba::python
