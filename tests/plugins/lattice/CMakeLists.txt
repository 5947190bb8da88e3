# The lattice planner: its search against brute force on a toy path form (sources compiled in),
# and the plugin through the registry on uav_path (and refused on spso_uav).
columba_add_test(lattice_test
  SOURCES lattice_test.cpp ${PROJECT_SOURCE_DIR}/plugins/lattice/search.cpp
          ${PROJECT_SOURCE_DIR}/plugins/lattice/station_grid.cpp
          ${PROJECT_SOURCE_DIR}/plugins/lattice/passages.cpp
          ${PROJECT_SOURCE_DIR}/plugins/lattice/corridors.cpp
  DEPENDS columba_plugin_lattice columba_plugin_uav_path columba_plugin_spso_uav
          columba_plugin_benchmarks)
target_include_directories(lattice_test PRIVATE ${PROJECT_SOURCE_DIR}/plugins/lattice)
