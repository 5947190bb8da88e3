# Elevation rasters for the problem plugins that plan over real terrain (uav_path, spso_uav).
#
#   columba_raster_grid  the grid itself (static, position-independent, hidden symbols)
#   columba_raster_io    libcolumba_raster_io.so beside libcolumba: the readers, through GDAL
#   columba_raster       what the plugins link: the grid and the readers' entry points, which
#                        open libcolumba_raster_io on the first read (columba/sibling_library.hpp),
#                        so a plugin that never reads a raster never loads GDAL
find_package(GDAL REQUIRED)

function(columba_raster_static target)
  set_target_properties(${target} PROPERTIES
    POSITION_INDEPENDENT_CODE ON
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
endfunction()

add_library(columba_raster_grid STATIC src/elevation_grid.cpp)
target_include_directories(columba_raster_grid PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(columba_raster_grid PUBLIC Columba::framework)
columba_raster_static(columba_raster_grid)

add_library(columba_raster_io SHARED
  src/read_elevation_grid.cpp
  src/read_georeference.cpp
  src/io_library.cpp)
target_link_libraries(columba_raster_io PRIVATE columba_raster_grid GDAL::GDAL)
set_target_properties(columba_raster_io PROPERTIES
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
install(TARGETS columba_raster_io LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

add_library(columba_raster STATIC src/open_on_first_read.cpp)
target_link_libraries(columba_raster PUBLIC columba_raster_grid)
columba_raster_static(columba_raster)
add_dependencies(columba_raster columba_raster_io)
