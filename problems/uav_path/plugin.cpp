// The uav_path plugin: one problem component.

#include "columba/plugin.hpp"

#include "uav_problem.hpp"

COLUMBA_PLUGIN(columba::problem_component<columba::uav::UavPathProblem>(
    "uav_path", "1.1.0",
    "UAV 3-D path planning over terrain and cylinder threats (docs/spec.md §2)"))
