find_package(CLI11 REQUIRED)

# The commands live in a library so that tests can reach their parts (path output, figures).
# The campaign machinery they drive is libcolumba_campaign (framework/campaign/).
add_library(columba_cli STATIC
  cli_support.cpp
  cmd_bench.cpp
  cmd_evaluate.cpp
  cmd_plot.cpp
  cmd_plugins.cpp
  cmd_report.cpp
  cmd_run.cpp
  cmd_table.cpp
  decision_vector.cpp
  path_output.cpp
  plot/convergence.cpp
  plot/data.cpp
  plot/figures.cpp
  plot/gnuplot.cpp
  plot/paths.cpp
  plot/world.cpp)
target_include_directories(columba_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(columba_cli PUBLIC Columba::framework Columba::campaign CLI11::CLI11)
# Missions (export, run --mission-out, evaluate --mission) read and write through GDAL and PROJ,
# in libcolumba_mission, which the commands open on first use (mission/library.hpp).
if(COLUMBA_HAVE_GDAL)
  add_subdirectory(mission)
  target_sources(columba_cli PRIVATE cmd_export.cpp mission_arguments.cpp mission_library.cpp)
  target_link_libraries(columba_cli PUBLIC columba_mission_options)
  add_dependencies(columba_cli columba_mission)
  target_compile_definitions(columba_cli PUBLIC COLUMBA_HAVE_MISSIONS=1)
endif()

add_executable(columba main.cpp)
target_link_libraries(columba PRIVATE columba_cli)
install(TARGETS columba RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
