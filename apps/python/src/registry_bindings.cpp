// columba.plugins() and columba.describe(name): what `columba plugins` and `columba plugins show`
// print, as Python data.

#include <pybind11/stl.h>

#include "bindings.hpp"
#include "convert.hpp"

namespace columba::python {

namespace {

py::dict component_dict(const ComponentInfo& info) {
  py::dict out;
  out["name"] = info.name;
  out["kind"] = to_string(info.kind);
  out["version"] = info.version;
  out["summary"] = info.summary;
  out["file"] = info.file.string();
  return out;
}

py::dict option_dict(const OptionSpec& spec) {
  py::dict out;
  out["name"] = spec.name;
  out["type"] = to_string(spec.type);
  out["default"] = to_python(spec.default_value);
  const bool numeric = spec.type == OptionType::integer || spec.type == OptionType::real;
  out["range"] = numeric ? py::object(py::str(spec.range.to_string())) : py::object(py::none());
  out["choices"] =
      spec.type == OptionType::choice ? py::object(py::cast(spec.choices)) : py::object(py::none());
  out["doc"] = spec.doc;
  return out;
}

py::list plugins() {
  py::list out;
  for (const auto kind : {ComponentKind::solver, ComponentKind::problem})
    for (const auto& info : shared_registry().components())
      if (info.kind == kind) out.append(component_dict(info));
  return out;
}

py::dict describe(const std::string& name) {
  const ComponentInfo& info = shared_registry().find_any(name);
  py::dict out = component_dict(info);
  py::list options;
  for (const auto& spec : info.options.specs()) options.append(option_dict(spec));
  out["options"] = options;
  return out;
}

}  // namespace

const Registry& shared_registry() {
  static const Registry registry = [] {
    Registry opened;
    for (const auto& failure : opened.failures_so_far()) {
      const std::string text = "skipped plugin " + failure.file.string() + ": " + failure.reason;
      if (PyErr_WarnEx(PyExc_RuntimeWarning, text.c_str(), 1) != 0) throw py::error_already_set();
    }
    return opened;
  }();
  return registry;
}

void bind_registry(py::module_& module) {
  module.def("plugins", &plugins,
             "Every solver and problem plugin found: a list of dicts with name, kind, version, "
             "summary and file (solvers first), as `columba plugins` lists them.");
  module.def("describe", &describe, py::arg("name"),
             "A plugin's declaration, as `columba plugins show NAME` prints it: name, kind, "
             "version, summary, file and options (each a dict with name, type, default, range, "
             "choices and doc).");
}

}  // namespace columba::python
