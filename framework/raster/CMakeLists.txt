# Elevation rasters for the problem plugins that plan over real terrain (uav_path, spso_uav), in
# columba::raster (include/columba/raster/). The readers need GDAL, loaded on first use
# (columba/internal/sibling_library.hpp):
#
#   columba_raster_grid  the grid itself (static, position-independent, hidden symbols)
#   columba_raster_io    libcolumba_raster_io.so beside libcolumba: the readers, through GDAL
#                        (src/io.hpp, src/io.cpp)
#   columba_raster       what the plugins link: the grid and the readers' front (src/loader.cpp),
#                        which opens libcolumba_raster_io on the first read, so a plugin that
#                        never reads a raster never loads GDAL
find_package(GDAL REQUIRED)

function(columba_raster_static target)
  set_target_properties(${target} PROPERTIES
    POSITION_INDEPENDENT_CODE ON
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
endfunction()

add_library(columba_raster_grid STATIC src/elevation_grid.cpp)
target_include_directories(columba_raster_grid PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(columba_raster_grid PUBLIC Columba::framework)
columba_raster_static(columba_raster_grid)
set_target_properties(columba_raster_grid PROPERTIES EXPORT_NAME raster_grid)

add_library(columba_raster_io SHARED
  src/read_elevation_grid.cpp
  src/read_georeference.cpp
  src/io.cpp)
target_link_libraries(columba_raster_io PRIVATE columba_raster_grid GDAL::GDAL)
set_target_properties(columba_raster_io PROPERTIES
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)

add_library(columba_raster STATIC src/loader.cpp)
add_library(Columba::raster ALIAS columba_raster)
target_link_libraries(columba_raster PUBLIC columba_raster_grid
                      PRIVATE $<BUILD_INTERFACE:columba_internal>)
columba_raster_static(columba_raster)
set_target_properties(columba_raster PROPERTIES EXPORT_NAME raster)
add_dependencies(columba_raster columba_raster_io)

install(TARGETS columba_raster_io LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS columba_raster_grid columba_raster EXPORT ColumbaTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/columba/raster DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/columba)
