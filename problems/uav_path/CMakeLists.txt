# The UAV path planning problem (docs/spec.md §2). The core is a static library so that the tests and the
# benchmark can reach its parts (scenario parsing, transform, cost) directly; the plugin is the
# core plus the descriptor.

# Bundle maps/*.json into the library: editing or adding a map re-runs CMake, which regenerates
# bundled_maps.cpp only when its text changes.
file(GLOB uav_map_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/maps/*.json)
list(SORT uav_map_files)
set(COLUMBA_UAV_MAP_ENTRIES "")
foreach(map_file IN LISTS uav_map_files)
  get_filename_component(map_name ${map_file} NAME_WE)
  file(READ ${map_file} map_text)
  string(APPEND COLUMBA_UAV_MAP_ENTRIES
         "    BundledMap{\"${map_name}\", R\"columba_map(${map_text})columba_map\"},\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${map_file})
endforeach()
configure_file(bundled_maps.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/bundled_maps.cpp @ONLY)

add_library(columba_uav_path_core STATIC
  scenario.cpp
  terrain.cpp
  raster_terrain.cpp
  model.cpp
  workspace.cpp
  path.cpp
  segment_peaks.cpp
  cost.cpp
  gradient.cpp
  least_squares.cpp
  constraints.cpp
  path_form.cpp
  report.cpp
  world.cpp
  geo.cpp
  uav_problem.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/bundled_maps.cpp)
target_include_directories(columba_uav_path_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(columba_uav_path_core PUBLIC Columba::framework columba_raster)
# No errno from sqrt (we never pass it a negative), so the loops over check points vectorise; no
# contraction into FMA, so every clone of a COLUMBA_VECTOR_CLONES loop (columba/vector_math.hpp)
# rounds alike and a cost is the same to the last bit on every x86-64.
target_compile_options(columba_uav_path_core PRIVATE -fno-math-errno -ffp-contract=off)
set_target_properties(columba_uav_path_core PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)

columba_add_plugin(uav_path SOURCES plugin.cpp LIBRARIES columba_uav_path_core)
