# The fleet problem (docs/spec.md §5) over uav_path's model (columba_uav_path_core), and its
# priority planner, which needs the fleet's own sub-problems and so lives in the same library.
add_library(columba_uav_fleet_core STATIC
  fleet_scenario.cpp
  fleet_model.cpp
  trajectory.cpp
  interactions.cpp
  fleet_form.cpp
  fleet_report.cpp
  fleet_problem.cpp
  pair_screen.cpp
  priority_planner.cpp)
target_include_directories(columba_uav_fleet_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(columba_uav_fleet_core PUBLIC columba_uav_path_core)
target_compile_options(columba_uav_fleet_core PRIVATE -fno-math-errno -ffp-contract=off)
set_target_properties(columba_uav_fleet_core PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)

columba_add_plugin(uav_fleet SOURCES plugin.cpp LIBRARIES columba_uav_fleet_core)
