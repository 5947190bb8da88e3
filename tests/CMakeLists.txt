find_package(GTest REQUIRED)
include(GoogleTest)

# Test programs go to tests/bin so they are not mistaken for the CLI's siblings.
set(COLUMBA_TEST_BIN_DIR ${PROJECT_BINARY_DIR}/tests/bin)


add_library(columba_test_support STATIC support/test_support.cpp)
target_include_directories(columba_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(columba_test_support PUBLIC Columba::framework GTest::gtest_main)
target_compile_definitions(columba_test_support PUBLIC
  COLUMBA_TEST_PLUGIN_DIR="${COLUMBA_PLUGIN_OUTPUT_DIR}"
  COLUMBA_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  COLUMBA_TEST_BINARY_DIR="${PROJECT_BINARY_DIR}"
  COLUMBA_CLI="${PROJECT_BINARY_DIR}/bin/columba"
  COLUMBA_TEST_PLUGINS_ROOT="${PROJECT_BINARY_DIR}/tests/plugins"
  $<$<BOOL:${COLUMBA_SANITIZE}>:COLUMBA_TEST_SANITIZED>)

# columba_add_test(NAME SOURCES src... [LIBRARIES lib...] [DEPENDS target...])
# One GoogleTest program; every TEST in it becomes a ctest case. DEPENDS names plugins or the CLI
# the test loads at run time, so they are built first.
function(columba_add_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;LIBRARIES;DEPENDS")
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE columba_test_support ${arg_LIBRARIES})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${COLUMBA_TEST_BIN_DIR})
  if(arg_DEPENDS)
    add_dependencies(${name} ${arg_DEPENDS})
  endif()
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "COLUMBA_PLUGIN_PATH=")
endfunction()

# The optional dependencies a test folder needs: those of the folder it mirrors (tests/plugins/ceres
# needs what plugins/ceres needs, columba_needs_* in the top-level CMakeLists.txt), and these.
set(columba_tests_need_plugins/ceres GDAL)  # its UAV case needs uav_path
set(columba_tests_need_plugins/nlopt GDAL)
set(columba_tests_need_plugins/ipopt GDAL)  # its pipeline case runs on uav_path
set(columba_tests_need_plugins/lattice GDAL)  # planned on uav_path
set(columba_tests_need_plugins/ompl GDAL)  # planned on uav_path
set(columba_tests_need_mission GDAL)  # missions of uav_path scenarios
set(columba_tests_need_raster GDAL)
set(columba_tests_need_viewer VIEWER GDAL)  # pages of uav_path runs
set(columba_tests_need_python PYTHON)  # the module (not built in the sanitizer build)
set(columba_tests_need_problems/uav_fleet NLOPT)  # its planner test polishes with SLSQP

# Every folder below with a CMakeLists.txt adds its own tests (tests/plugins/pio, tests/cli, ...).
file(GLOB_RECURSE test_lists ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
list(SORT test_lists)
foreach(list_file IN LISTS test_lists)
  get_filename_component(dir ${list_file} DIRECTORY)
  file(RELATIVE_PATH folder ${CMAKE_CURRENT_SOURCE_DIR} ${dir})
  set(skip "")
  foreach(need IN LISTS columba_needs_${folder} columba_tests_need_${folder})
    if(NOT COLUMBA_HAVE_${need})
      set(skip ${need})
    endif()
  endforeach()
  if(skip)
    message(STATUS "Columba: tests/${folder} skipped (COLUMBA_WITH_${skip} is off or its package was not found)")
  elseif(folder MATCHES "^bench" AND NOT COLUMBA_BUILD_BENCHMARKS)
    message(STATUS "Columba: tests/${folder} skipped (benchmarks, not tests; COLUMBA_BUILD_BENCHMARKS is off)")
  elseif(folder MATCHES "^fuzz" AND NOT COLUMBA_FUZZ)
    continue()  # the fuzz targets: only in the sanitizer build (./make.sh fuzz)
  else()
    add_subdirectory(${dir})
  endif()
endforeach()
