// The pagmo plugin: one `pagmo:ALGORITHM` solver component per row of the algorithm table.

#include "columba/plugin.hpp"

#include "algorithms.hpp"
#include "pagmo_solver.hpp"

COLUMBA_PLUGIN(columba::solver_family<columba::pagmo::PagmoSolver>(
    columba::pagmo::algorithms(), "1.0.0",
    [](const columba::pagmo::Algorithm& a) { return "pagmo:" + a.name; },
    [](const columba::pagmo::Algorithm& a) {
      return "pagmo 2.18 " + a.summary + " (" + a.url() + ")";
    }))
