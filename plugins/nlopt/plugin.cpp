// The NLopt plugin: one `nlopt:ALGORITHM` solver component per row of the algorithm table.

#include "columba/plugin.hpp"

#include <string>

#include "algorithms.hpp"
#include "nlopt_solver.hpp"

COLUMBA_PLUGIN(columba::solver_family<columba::nlopt::NloptSolver>(
    columba::nlopt::algorithms(), "1.0.0",
    [](const columba::nlopt::Algorithm& a) { return "nlopt:" + a.name(); },
    [](const columba::nlopt::Algorithm& a) { return std::string("NLopt ") + a.summary; }))
