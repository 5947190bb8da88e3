// The probe solvers of probe_solvers.hpp, for the pipeline, record and CLI tests.

#include "probe_solvers.hpp"

COLUMBA_PLUGIN(columba::solver_component<columba::test_plugins::RandomSearch>(
                   "random_search", "0.1.0", "Uniform random search (test plugin)"),
               columba::solver_component<columba::test_plugins::FarCorner>(
                   "far_corner", "0.1.0",
                   "Evaluates the corner farthest from its start (test plugin)"))
