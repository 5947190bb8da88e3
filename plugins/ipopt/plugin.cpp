// The IPOPT plugin: one solver component, `ipopt`.

#include "columba/plugin.hpp"

#include "ipopt_solver.hpp"

COLUMBA_PLUGIN(columba::solver_component<columba::ipopt::IpoptSolver>(
    "ipopt", "1.0.0",
    "IPOPT interior-point refiner for large sparse constrained problems, limited-memory Hessian "
    "(https://coin-or.github.io/Ipopt/)"))
