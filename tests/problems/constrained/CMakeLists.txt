# The example pressure vessel (examples/third_party_problem), built in its own folder so that one
# test can load it beside the bundled plugins, as the SDK test does through an install.
set(example_problem_dir ${PROJECT_BINARY_DIR}/tests/plugins/constrained_example)
columba_add_plugin(test_example_pressure_vessel
  SOURCES ${PROJECT_SOURCE_DIR}/examples/third_party_problem/pressure_vessel.cpp
  NO_INSTALL OUTPUT_DIRECTORY ${example_problem_dir})

columba_add_test(constrained_test SOURCES constrained_test.cpp
  DEPENDS columba_plugin_constrained columba_plugin_test_example_pressure_vessel)
target_compile_definitions(constrained_test PRIVATE
  COLUMBA_EXAMPLE_PROBLEM_DIR="${example_problem_dir}")
