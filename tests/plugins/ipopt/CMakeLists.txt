# The ipopt plugin through the registry; the refiner test problems are shared with the nlopt suite.
columba_add_test(ipopt_test SOURCES ipopt_test.cpp cec2006_test.cpp uav_pipeline_test.cpp
                 difference_hessian_test.cpp ${PROJECT_SOURCE_DIR}/plugins/ipopt/difference_hessian.cpp
                 DEPENDS columba_plugin_ipopt columba_plugin_constrained columba_plugin_uav_path
                         columba_plugin_lattice columba_plugin_benchmarks)
target_include_directories(ipopt_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../nlopt
                                              ${PROJECT_SOURCE_DIR}/plugins/ipopt)
