find_package(CLI11 REQUIRED)

# The commands live in a library so that tests can reach their parts (path output, figures).
# The campaign machinery they drive is libcolumba_campaign (framework/campaign/).
add_library(columba_cli STATIC
  cli_support.cpp
  cmd_bench.cpp
  cmd_evaluate.cpp
  cmd_export.cpp
  cmd_plot.cpp
  cmd_plugins.cpp
  cmd_report.cpp
  cmd_run.cpp
  cmd_table.cpp
  decision_vector.cpp
  mission_arguments.cpp
  path_output.cpp
  plot/convergence.cpp
  plot/data.cpp
  plot/figures.cpp
  plot/gnuplot.cpp
  plot/paths.cpp
  plot/world.cpp)
target_include_directories(columba_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# Missions (export, run --mission-out, evaluate --mission) go through Columba::mission, whose
# writers and readers (libcolumba_mission_io, with GDAL and PROJ) it opens on first use; in a
# build without them, the commands say that missions were not built (columba/mission/loader.hpp).
target_link_libraries(columba_cli
  PUBLIC Columba::framework Columba::campaign Columba::mission CLI11::CLI11
         $<BUILD_INTERFACE:columba_internal>)
if(TARGET columba_mission_io)
  add_dependencies(columba_cli columba_mission_io)
endif()

add_executable(columba main.cpp)
target_link_libraries(columba PRIVATE columba_cli)
install(TARGETS columba RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
