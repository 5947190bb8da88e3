# columba_raster: elevation rasters read through GDAL, for the problem plugins that plan over
# real terrain (uav_path, spso_uav). A static library compiled as position-independent code so it
# links into those MODULE plugins; it is not a plugin itself and exports no descriptor.
find_package(GDAL REQUIRED)

add_library(columba_raster STATIC
  src/elevation_grid.cpp
  src/read_elevation_grid.cpp
  src/read_georeference.cpp)
target_include_directories(columba_raster PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(columba_raster PUBLIC Columba::framework PRIVATE GDAL::GDAL)
set_target_properties(columba_raster PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
