// One of two libraries that both define the solver "twin": the registry must refuse the pair.

#include "probe_solvers.hpp"

COLUMBA_PLUGIN(columba::solver_component<columba::test_plugins::RandomSearch>(
    "twin", "1.0.0-a", "First of two solvers with the same name (test plugin)"))
