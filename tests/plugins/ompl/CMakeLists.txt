# The OMPL planners: resampling and the planner table against OMPL itself (sources compiled in),
# and the plugin through the registry on uav_path, spso_uav and a 2-D toy path form.
find_package(ompl QUIET)
list(FILTER OMPL_LIBRARIES INCLUDE REGEX "libompl")  # as in plugins/ompl/CMakeLists.txt
columba_add_test(ompl_test
  SOURCES ompl_test.cpp ${PROJECT_SOURCE_DIR}/plugins/ompl/resample.cpp
          ${PROJECT_SOURCE_DIR}/plugins/ompl/planners.cpp
  LIBRARIES ${OMPL_LIBRARIES}
  DEPENDS columba_plugin_ompl columba_plugin_uav_path columba_plugin_spso_uav
          columba_plugin_benchmarks)
if(TARGET columba_plugin_nlopt)  # the planner-then-SLSQP pipelines; skipped without NLopt
  add_dependencies(ompl_test columba_plugin_nlopt)
endif()
target_include_directories(ompl_test PRIVATE ${PROJECT_SOURCE_DIR}/plugins/ompl)
target_include_directories(ompl_test SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
# `columba table --format ompl` read back by OMPL's own ompl_benchmark_statistics (ompl-demos).
columba_add_test(ompl_log_test
  SOURCES ompl_log_test.cpp
  DEPENDS columba columba_plugin_ompl columba_plugin_uav_path)
