# The pigeon-inspired solvers pio, qpio and aoqpio in one plugin library (docs/spec.md §1.2-1.4).
columba_add_plugin(pio SOURCES
  plugin.cpp
  pio.cpp
  qpio.cpp
  aoqpio.cpp
  quantum.cpp
  pigeon_solver.cpp
  landmark.cpp
  swarm.cpp
  settings.cpp
  formulas.cpp)
