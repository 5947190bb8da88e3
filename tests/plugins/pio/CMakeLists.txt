# The pio plugin: its formulas and shared phases compiled in directly (they are internal to the
# plugin), the three solvers through the registry like any user.
set(pio_dir ${PROJECT_SOURCE_DIR}/plugins/pio)

columba_add_test(pio_formulas_test SOURCES
  formulas_test.cpp
  landmark_test.cpp
  ${pio_dir}/formulas.cpp
  ${pio_dir}/landmark.cpp
  ${pio_dir}/settings.cpp
  ${pio_dir}/swarm.cpp)
target_include_directories(pio_formulas_test PRIVATE ${pio_dir})

columba_add_test(pio_solvers_test SOURCES
  options_test.cpp
  solvers_test.cpp
  DEPENDS columba_plugin_pio columba_plugin_benchmarks)
