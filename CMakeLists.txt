cmake_minimum_required(VERSION 3.25)
project(Columba VERSION 0.1.0 DESCRIPTION "Plugin-based optimisation framework for UAV path planning"
        LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(COLUMBA_WERROR "Treat compiler warnings as errors (on in CI)" OFF)
option(COLUMBA_BUILD_TESTS "Build the GoogleTest suites and the benchmarks" ON)
option(COLUMBA_SANITIZE "Build with AddressSanitizer and UBSan" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 reports false -Wrestrict positives inside std::string concatenation (GCC bug 105651).
  add_compile_options(-Wno-restrict)
endif()
if(COLUMBA_WERROR)
  add_compile_options(-Werror)
endif()
if(COLUMBA_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
# The build tree mirrors the install tree: bin/columba finds ../lib/columba/plugins in both.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(COLUMBA_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/columba/plugins)
set(COLUMBA_PLUGIN_OUTPUT_DIR ${PROJECT_BINARY_DIR}/${COLUMBA_PLUGIN_INSTALL_DIR})
set(COLUMBA_DATA_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/columba)
set(CMAKE_BUILD_RPATH_USE_ORIGIN ON)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS filesystem)
find_package(Threads REQUIRED)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(ColumbaPlugin)

add_subdirectory(framework)

# Every plugin folder with a CMakeLists.txt builds itself; adding one needs no edit here.
file(GLOB columba_plugin_dirs LIST_DIRECTORIES true ${PROJECT_SOURCE_DIR}/plugins/*
     ${PROJECT_SOURCE_DIR}/problems/*)
list(SORT columba_plugin_dirs)
foreach(dir IN LISTS columba_plugin_dirs)
  if(EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

add_subdirectory(apps)

if(COLUMBA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

include(ColumbaPackage OPTIONAL)
