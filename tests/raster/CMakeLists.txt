find_package(GDAL REQUIRED)
columba_add_test(columba_raster_test
  SOURCES elevation_grid_test.cpp read_elevation_grid_test.cpp
  LIBRARIES columba_raster GDAL::GDAL)
