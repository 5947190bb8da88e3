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
  cmd_view.cpp
  decision_vector.cpp
  mission_arguments.cpp
  path_output.cpp
  plot/convergence.cpp
  plot/data.cpp
  plot/figures.cpp
  plot/gnuplot.cpp
  plot/paths.cpp
  plot/separation.cpp
  plot/separation_figure.cpp
  plot/world.cpp
  view/page.cpp
  view/page_data.cpp
  view/view_input.cpp)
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
# `columba view` inlines the page's assets from <prefix>/share/columba/viewer (apps/viewer/).
file(RELATIVE_PATH viewer_from_bin /${CMAKE_INSTALL_BINDIR} /${COLUMBA_VIEWER_INSTALL_DIR})
target_compile_definitions(columba_cli PRIVATE
  COLUMBA_VIEWER_FROM_BIN="${viewer_from_bin}"
  COLUMBA_VIEWER_INSTALL_DIR="${CMAKE_INSTALL_FULL_DATADIR}/columba/viewer")
target_link_libraries(columba_cli PRIVATE Boost::filesystem)
if(TARGET columba_viewer_page)
  add_dependencies(columba_cli columba_viewer_page)
endif()

add_executable(columba main.cpp)
target_link_libraries(columba PRIVATE columba_cli)
install(TARGETS columba RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
