#pragma once
// The arguments of a run as Python gives them, read into the framework's terms with the CLI's
// checks and messages: shared by columba.run() and columba.AskTell.

#include <pybind11/pybind11.h>

#include <cstdint>
#include <optional>
#include <vector>

#include "columba/budget.hpp"
#include "columba/pipeline_spec.hpp"
#include "columba/types.hpp"

namespace columba::python {

namespace py = pybind11;

// A solver or pipeline: "aoqpio", "aoqpio -> nlopt:LN_BOBYQA", a pipeline file (a path ending
// in .json, str or os.PathLike) or the JSON form as Python lists and dicts; `options` (a dict or
// None) as --solver-opt KEY=VALUE gives them ("Nc1", or "1.Nc1" in a longer pipeline).
PipelineSpec pipeline_of(py::handle solver, py::handle options);
// An integer in [0, 2^64 - 1], as --seed takes it.
std::uint64_t seed_of(py::handle seed);
// --budget-evals (an integer >= 1) and --budget-seconds (a finite number > 0); None: no limit.
Budget budget_of(py::handle evaluations, py::handle seconds);
// None, one point (1-D) or several (2-D rows).
std::vector<Vector> start_of(py::handle start, Eigen::Index dimension);

}  // namespace columba::python
