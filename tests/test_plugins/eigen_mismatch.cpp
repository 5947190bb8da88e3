// A sound plugin built with other Eigen settings than libcolumba's: CMakeLists.txt compiles it
// with -DEIGEN_MAX_ALIGN_BYTES=32 (what -mavx gives), which also turns Eigen's plain-malloc
// allocation off. The registry must refuse it from its recorded settings before calling anything
// (the vectors it would return could not be freed by libcolumba); one that skipped the check would
// list "misaligned".

#include "probe_solvers.hpp"

static_assert(EIGEN_MAX_ALIGN_BYTES == 32 && EIGEN_MALLOC_ALREADY_ALIGNED == 0,
              "this test plugin must be built with -DEIGEN_MAX_ALIGN_BYTES=32");

COLUMBA_PLUGIN(columba::solver_component<columba::test_plugins::RandomSearch>(
    "misaligned", "0.1.0", "Built with EIGEN_MAX_ALIGN_BYTES=32 (test plugin)"))
