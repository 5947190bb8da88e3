# uav_bench: ns per evaluate, gradient and residuals of uav_path for W = 30 on each bundled map,
# one thread. A plain program, not a ctest case: run build/tests/bin/uav_bench.
find_package(benchmark REQUIRED)
add_executable(uav_bench uav_bench.cpp)
target_link_libraries(uav_bench PRIVATE columba_uav_path_core benchmark::benchmark)
set_target_properties(uav_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${COLUMBA_TEST_BIN_DIR})
