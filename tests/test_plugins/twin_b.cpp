// The second library defining the solver "twin" (see twin_a.cpp).

#include "probe_solvers.hpp"

COLUMBA_PLUGIN(columba::solver_component<columba::test_plugins::RandomSearch>(
    "twin", "1.0.0-b", "Second of two solvers with the same name (test plugin)"))
