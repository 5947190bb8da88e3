// A sound plugin placed beside broken files: it must still load when they are skipped.

#include "probe_solvers.hpp"

COLUMBA_PLUGIN(columba::solver_component<columba::test_plugins::RandomSearch>(
    "survivor", "0.1.0", "A sound plugin among broken files (test plugin)"))
