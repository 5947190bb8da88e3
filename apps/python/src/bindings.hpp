#pragma once
// The parts of the extension module _columba, one binding file per concept (the package
// columba/ re-exports them with its pure-Python half).

#include <pybind11/pybind11.h>

#include "columba/registry.hpp"

namespace columba::python {

namespace py = pybind11;

// The one registry of the process, over the default search path (the plugins beside libcolumba,
// then COLUMBA_PLUGIN_PATH), opened on first use; plugin files that fail to load are reported
// as Python warnings, as the CLI reports them on stderr.
const Registry& shared_registry();

void bind_registry(py::module_& module);  // plugins(), describe()
void bind_problem(py::module_& module);   // Problem
void bind_run(py::module_& module);       // _run()
void bind_ask_tell(py::module_& module);  // AskTell
void bind_campaign(py::module_& module);  // _table(), _cli_path()

}  // namespace columba::python
