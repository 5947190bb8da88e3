# The ceres plugin through the registry; the refiner test problems are shared with the nlopt suite.
columba_add_test(ceres_test SOURCES ceres_test.cpp uav_test.cpp
                 DEPENDS columba_plugin_ceres columba_plugin_benchmarks columba_plugin_uav_path)
target_include_directories(ceres_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../nlopt)
