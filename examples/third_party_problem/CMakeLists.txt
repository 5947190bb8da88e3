# A third-party problem plugin, built against an installed Columba alone:
#
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/path/to/columba/prefix
#   cmake --build build
#   COLUMBA_PLUGIN_PATH=$PWD/build columba run --problem pressure_vessel --solver aoqpio
cmake_minimum_required(VERSION 3.20)
project(columba_pressure_vessel VERSION 1.0.0 LANGUAGES CXX)

find_package(Columba 0.1 REQUIRED)

# Builds build/columba_pressure_vessel.so; `cmake --install` puts it in
# <prefix>/lib/columba/plugins (set COLUMBA_PLUGIN_INSTALL_DIR to change that).
columba_add_plugin(pressure_vessel SOURCES pressure_vessel.cpp)

# The plugin's test program (docs/plugins.md, "Testing a plugin"): GoogleTest, against the
# installed SDK, loading the plugin from this build folder. Off unless asked for:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=... -DPRESSURE_VESSEL_TESTS=ON && ctest --test-dir build
option(PRESSURE_VESSEL_TESTS "Build the plugin's GoogleTest program" OFF)
if(PRESSURE_VESSEL_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(pressure_vessel_test pressure_vessel_test.cpp)
  target_link_libraries(pressure_vessel_test PRIVATE Columba::framework GTest::gtest_main)
  target_compile_definitions(pressure_vessel_test PRIVATE
    PRESSURE_VESSEL_PLUGIN_DIR="$<TARGET_FILE_DIR:columba_plugin_pressure_vessel>")
  add_dependencies(pressure_vessel_test columba_plugin_pressure_vessel)
  gtest_discover_tests(pressure_vessel_test)
endif()
