find_package(GDAL REQUIRED)  # the raster test writes its GeoTIFF through GDAL
columba_add_test(uav_path_test
  SOURCES scenario_test.cpp terrain_test.cpp path_test.cpp cost_test.cpp gradient_test.cpp constraints_test.cpp
          sparse_jacobian_test.cpp
          plugin_test.cpp raster_test.cpp allocation_test.cpp oracle_test.cpp geo_test.cpp
          suite_test.cpp segment_peaks_test.cpp
  LIBRARIES columba_uav_path_core GDAL::GDAL
  DEPENDS columba_plugin_uav_path columba_plugin_pso columba_plugin_lattice columba_plugin_nlopt)

# The scenario suite is what its generator writes, to the byte (Debian's python3 with numpy, and
# gdal_translate for the DEMs).
add_test(NAME uav_path_suite_regenerates
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/problems/uav_path/suite/generate.py --check)
