#pragma once
// Values between Python and the framework: JSON documents as Python's dicts, lists and numbers,
// points as 1-D numpy arrays and populations as 2-D arrays of rows (one point per row, NumPy's
// and SciPy's convention; the framework's populations hold one point per column).

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>
#include <string>

#include "columba/types.hpp"

namespace columba::python {

namespace py = pybind11;

// Doubles come back exactly; +-inf and NaN (which JSON text cannot hold) stay floats.
py::object to_python(const nlohmann::json& value);
// None, bool, int, float, str, lists, tuples, dicts with str keys, numpy scalars and arrays; any
// other type is a usage error naming `where` and the type.
nlohmann::json to_json(py::handle value, const std::string& where);

// A 1-D sequence of numbers as a point; `size` >= 0 requires that many entries.
Vector to_vector(py::handle value, const std::string& where, Eigen::Index size = -1);
py::array_t<double> to_numpy(ConstVectorRef x);
// An N x D array-like (rows) as a D x N population; `dimension` is D.
Population to_population(py::handle rows, Eigen::Index dimension, const std::string& where);
// A D x N population as an N x D array of rows.
py::array_t<double> to_rows(const Eigen::Ref<const Population>& points);

}  // namespace columba::python
