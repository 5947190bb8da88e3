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
# Lets the vectoriser turn the moves' selects (and those of columba/vector_math.hpp) into vector
# blends; values are unchanged: nothing here reads floating-point exception flags. No contraction
# into FMA, so the AVX2 clones (COLUMBA_VECTOR_CLONES) give the baseline's bits.
target_compile_options(columba_plugin_pio PRIVATE -fno-trapping-math -ffp-contract=off)
