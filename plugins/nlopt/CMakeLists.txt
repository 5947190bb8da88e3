# The `nlopt:` family: every local NLopt algorithm as a refiner, one library, one table.
find_package(NLopt REQUIRED)

columba_add_plugin(nlopt
  SOURCES
    plugin.cpp
    algorithms.cpp
    nlopt_solver.cpp
    objective.cpp
  LIBRARIES NLopt::nlopt)
