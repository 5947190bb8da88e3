find_package(CLI11 REQUIRED)

# The commands live in a library so that tests can reach their parts (tables, statistics).
add_library(columba_cli STATIC
  campaign_cluster.cpp
  campaign_diff.cpp
  campaign_progress.cpp
  campaign_results.cpp
  campaign_runner.cpp
  campaign_spec.cpp
  campaign_plot_convergence.cpp
  campaign_plot_data.cpp
  campaign_plot_gnuplot.cpp
  campaign_plot_paths.cpp
  campaign_plot_world.cpp
  campaign_table.cpp
  cmd_bench.cpp
  cli_support.cpp
  cmd_evaluate.cpp
  cmd_plot.cpp
  cmd_plugins.cpp
  cmd_run.cpp
  cmd_table.cpp
  path_output.cpp
  statistics.cpp
  text_table.cpp)
target_include_directories(columba_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(columba_cli PUBLIC Columba::framework CLI11::CLI11)

# Optional MPI for `columba bench` (campaign_cluster.cpp): on when Open MPI (or another MPI) is
# found. The option lives here because the campaign code is its only user; it is a cache variable,
# so the tests see it too.
# Only MPI's C interface is used (the project enables no C compiler, hence the CXX component
# without the deprecated C++ bindings).
set(MPI_CXX_SKIP_MPICXX ON CACHE BOOL "Skip the MPI C++ bindings")
find_package(MPI COMPONENTS CXX QUIET)
option(COLUMBA_WITH_MPI "Spread `columba bench` campaigns over MPI ranks" ${MPI_CXX_FOUND})
if(COLUMBA_WITH_MPI)
  if(NOT MPI_CXX_FOUND)
    message(FATAL_ERROR "COLUMBA_WITH_MPI is ON but no MPI was found (Debian: libopenmpi-dev openmpi-bin)")
  endif()
  target_link_libraries(columba_cli PUBLIC MPI::MPI_CXX)
  target_compile_definitions(columba_cli PRIVATE COLUMBA_WITH_MPI)
endif()
message(STATUS "Columba: MPI for campaigns ${COLUMBA_WITH_MPI}")

add_executable(columba main.cpp)
target_link_libraries(columba PRIVATE columba_cli)
install(TARGETS columba RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
