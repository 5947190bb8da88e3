// The OMPL plugin: one `ompl:PLANNER` solver component per row of the planner table.

#include "columba/plugin.hpp"

#include "ompl_solver.hpp"
#include "planners.hpp"

COLUMBA_PLUGIN(columba::solver_family<columba::ompl::OmplSolver>(
    columba::ompl::planners(), "1.0.0",
    [](const columba::ompl::Planner& p) { return "ompl:" + p.name; },
    [](const columba::ompl::Planner& p) {
      return "OMPL 1.5 " + p.summary + " on the problem's path form (" + p.url() + ")";
    }))
