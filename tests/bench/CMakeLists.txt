# Google Benchmark programs: the measurements of docs/performance.md, run by hand, never ctest
# cases (tests do not time things). Debian package: libbenchmark-dev.
find_package(benchmark REQUIRED)

add_executable(evaluator_bench evaluator_bench.cpp)
target_link_libraries(evaluator_bench PRIVATE Columba::framework benchmark::benchmark)
target_compile_definitions(evaluator_bench PRIVATE
  COLUMBA_BENCH_PLUGIN_DIR="${COLUMBA_PLUGIN_OUTPUT_DIR}")
set_target_properties(evaluator_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${COLUMBA_TEST_BIN_DIR})
add_dependencies(evaluator_bench columba_plugin_benchmarks)

add_executable(solver_bench solver_bench.cpp)
target_link_libraries(solver_bench PRIVATE Columba::framework benchmark::benchmark)
target_compile_definitions(solver_bench PRIVATE
  COLUMBA_BENCH_PLUGIN_DIR="${COLUMBA_PLUGIN_OUTPUT_DIR}")
set_target_properties(solver_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${COLUMBA_TEST_BIN_DIR})
add_dependencies(solver_bench columba_plugin_benchmarks columba_plugin_pso columba_plugin_pio
  columba_plugin_uav_path)
