#include "convert.hpp"

#include "columba/error.hpp"

namespace columba::python {

py::object to_python(const nlohmann::json& value) {
  switch (value.type()) {
    case nlohmann::json::value_t::null:
    case nlohmann::json::value_t::discarded:
      return py::none();
    case nlohmann::json::value_t::boolean:
      return py::bool_(value.get<bool>());
    case nlohmann::json::value_t::number_integer:
      return py::int_(value.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(value.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float:
      return py::float_(value.get<double>());
    case nlohmann::json::value_t::string:
      return py::str(value.get_ref<const std::string&>());
    case nlohmann::json::value_t::array: {
      py::list list;
      for (const auto& item : value) list.append(to_python(item));
      return list;
    }
    case nlohmann::json::value_t::object: {
      py::dict dict;
      for (const auto& [key, item] : value.items()) dict[py::str(key)] = to_python(item);
      return dict;
    }
    case nlohmann::json::value_t::binary:
      break;
  }
  throw Error("a binary JSON value has no Python form");
}

namespace {

std::string type_name(py::handle value) {
  return py::str(py::type::handle_of(value).attr("__name__"));
}

nlohmann::json sequence_to_json(py::handle value, const std::string& where) {
  nlohmann::json array = nlohmann::json::array();
  for (py::handle item : value) array.push_back(to_json(item, where));
  return array;
}

std::string shape_text(const py::array& array) {
  std::string text = "(";
  for (py::ssize_t i = 0; i < array.ndim(); ++i)
    text += (i ? ", " : "") + std::to_string(array.shape(i));
  return text + (array.ndim() == 1 ? ",)" : ")");
}

}  // namespace

nlohmann::json to_json(py::handle value, const std::string& where) {
  if (value.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>();
  if (py::isinstance<py::int_>(value)) return value.cast<std::int64_t>();
  if (py::isinstance<py::float_>(value)) return value.cast<double>();
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::dict>(value)) {
    nlohmann::json object = nlohmann::json::object();
    for (const auto& [key, item] : value.cast<py::dict>()) {
      if (!py::isinstance<py::str>(key))
        throw usage_error(where + ": a key must be a string, got " + type_name(key));
      object[key.cast<std::string>()] = to_json(item, where + "." + key.cast<std::string>());
    }
    return object;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value))
    return sequence_to_json(value, where);
  if (py::isinstance<py::array>(value)) return to_json(value.attr("tolist")(), where);
  // numpy scalars: np.float64 is a float already; np.int64 and np.bool_ are not.
  const py::module_ numpy = py::module_::import("numpy");
  if (py::isinstance(value, numpy.attr("bool_"))) return value.cast<bool>();
  if (py::isinstance(value, numpy.attr("integer"))) return value.cast<std::int64_t>();
  if (py::isinstance(value, numpy.attr("floating"))) return value.cast<double>();
  throw usage_error(where + ": a " + type_name(value) +
                    " has no JSON form (give None, a bool, a number, a string, a list or a dict)");
}

Vector to_vector(py::handle value, const std::string& where, Eigen::Index size) {
  py::array_t<double, py::array::c_style | py::array::forcecast> array;
  try {
    array = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
  } catch (const py::error_already_set&) {
  }
  if (!array || array.ndim() != 1)
    throw usage_error(where + ": expected a 1-D sequence of numbers, got " +
                      (array ? std::to_string(array.ndim()) + "-D array" : type_name(value)));
  const auto n = static_cast<Eigen::Index>(array.shape(0));
  if (size >= 0 && n != size)
    throw usage_error(where + ": expected " + std::to_string(size) + " entries, got " +
                      std::to_string(n));
  return Eigen::Map<const Vector>(array.data(), n);
}

py::array_t<double> to_numpy(ConstVectorRef x) {
  py::array_t<double> array(x.size());
  Eigen::Map<Vector>(array.mutable_data(), x.size()) = x;
  return array;
}

Population to_population(py::handle rows, Eigen::Index dimension, const std::string& where) {
  py::array_t<double, py::array::c_style | py::array::forcecast> array;
  try {
    array = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(rows);
  } catch (const py::error_already_set&) {
  }
  if (!array || array.ndim() != 2 || array.shape(1) != dimension)
    throw usage_error(where + ": expected a 2-D array of points as rows, N x " +
                      std::to_string(dimension) + ", got " +
                      (array ? "an array of shape " + shape_text(array) : "a " + type_name(rows)));
  // Row-major N x D is column-major D x N: the same bytes.
  return Eigen::Map<const Population>(array.data(), dimension,
                                      static_cast<Eigen::Index>(array.shape(0)));
}

py::array_t<double> to_rows(const Eigen::Ref<const Population>& points) {
  py::array_t<double> array({points.cols(), points.rows()});
  Eigen::Map<Population>(array.mutable_data(), points.rows(), points.cols()) = points;
  return array;
}

}  // namespace columba::python
