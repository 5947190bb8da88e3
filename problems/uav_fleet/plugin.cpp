// The uav_fleet plugin: the fleet problem and its priority planner.

#include "columba/plugin.hpp"

#include "fleet_problem.hpp"
#include "priority_planner.hpp"

COLUMBA_PLUGIN(
    columba::problem_component<columba::fleet::FleetProblem>(
        "uav_fleet", "1.0.0",
        "several UAVs over one uav_path world: separation and arrival (docs/spec.md §5)"),
    columba::solver_component<columba::fleet::PriorityPlanner>(
        "fleet:priority", "1.0.0",
        "priority planning of a uav_fleet: each vehicle alone, then against the ones "
        "before it, then a joint polish"))
