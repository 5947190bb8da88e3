// The extension module behind the package columba (apps/python/columba/__init__.py).

#include "bindings.hpp"
#include "columba/version.hpp"
#include "errors.hpp"

PYBIND11_MODULE(_columba, module) {
  namespace python = columba::python;
  module.doc() = "Columba's framework (registry, problems, runs, ask/tell) for the package columba";
  module.attr("__version__") = columba::version();
  python::bind_errors(module);
  python::bind_registry(module);
  python::bind_problem(module);
  python::bind_run(module);
  python::bind_ask_tell(module);
  python::bind_campaign(module);
}
