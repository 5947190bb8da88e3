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
option(COLUMBA_BUILD_BENCHMARKS "Build the Google Benchmark programs (tests/bench*; not tests)" ON)
option(COLUMBA_SANITIZE "Build with AddressSanitizer and UBSan (./make.sh sanitize)" OFF)
option(COLUMBA_FUZZ "Build the libFuzzer targets of tests/fuzz (clang, with COLUMBA_SANITIZE)" OFF)
# Optional dependencies: each is looked for only when its option is on, and what needs it is
# skipped with a message when it is not found, so a machine without Ceres still builds the rest.
option(COLUMBA_WITH_CERES "Build the Ceres refiners (plugins/ceres)" ON)
option(COLUMBA_WITH_NLOPT "Build the NLopt refiners (plugins/nlopt)" ON)
option(COLUMBA_WITH_GDAL "Build the raster and mission libraries' readers and writers (GDAL, PROJ; framework/raster, framework/mission) and the problems that use rasters (uav_path, spso_uav)" ON)
option(COLUMBA_WITH_MPI "Spread campaigns over MPI ranks (framework/campaign)" ON)
option(COLUMBA_WITH_OMPL "Build the OMPL planners (plugins/ompl)" ON)
option(COLUMBA_WITH_PAGMO "Build the pagmo 2 algorithms (plugins/pagmo)" ON)
option(COLUMBA_WITH_IPOPT "Build the IPOPT refiner (plugins/ipopt)" ON)
option(COLUMBA_WITH_VIEWER "Bundle the page of `columba view` (apps/viewer: Node.js, three.js from npm)" ON)
option(COLUMBA_WITH_PYTHON "Build the Python module columba (apps/python; pybind11, numpy)" ON)

# Our warnings, linked PRIVATE to every target of this tree (see the end of this file), so that
# neither a third party building against the SDK nor Eigen's headers inherit them.
add_library(columba_warnings INTERFACE)
target_compile_options(columba_warnings INTERFACE -Wall -Wextra -Wpedantic
  # GCC 12 reports false -Wrestrict positives inside std::string concatenation (GCC bug 105651).
  $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict>
  $<$<BOOL:${COLUMBA_WERROR}>:-Werror>)

# The sanitizer build: every UBSan report is fatal (no recovery), as ASan's are, so a report
# fails the test that caused it. COLUMBA_SANITIZE_FLAGS is also what tests/sdk passes to the
# third-party builds, which must match (docs/plugins.md, "Flags that must match").
if(COLUMBA_SANITIZE)
  set(COLUMBA_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all
      -fno-omit-frame-pointer)
  add_compile_options(${COLUMBA_SANITIZE_FLAGS})
  add_link_options(${COLUMBA_SANITIZE_FLAGS})
endif()
if(COLUMBA_FUZZ AND NOT (CMAKE_CXX_COMPILER_ID STREQUAL "Clang" AND COLUMBA_SANITIZE))
  message(FATAL_ERROR "COLUMBA_FUZZ needs clang (libFuzzer) and COLUMBA_SANITIZE=ON; "
                      "./make.sh fuzz configures both")
endif()

include(GNUInstallDirs)
# The build tree mirrors the install tree: bin/columba finds ../lib/columba/plugins in both.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(COLUMBA_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/columba/plugins)
set(COLUMBA_PLUGIN_OUTPUT_DIR ${PROJECT_BINARY_DIR}/${COLUMBA_PLUGIN_INSTALL_DIR})
set(COLUMBA_DATA_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/columba)
set(COLUMBA_VIEWER_INSTALL_DIR ${COLUMBA_DATA_INSTALL_DIR}/viewer)
set(CMAKE_BUILD_RPATH_USE_ORIGIN ON)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS filesystem)
find_package(Threads REQUIRED)

# COLUMBA_HAVE_<DEP>: the option is on and the package was found.
function(columba_optional_dependency dep package)
  set(have OFF)
  if(COLUMBA_WITH_${dep})
    find_package(${package} ${ARGN} QUIET)
    if(${package}_FOUND OR ${package}_CXX_FOUND)
      set(have ON)
    else()
      message(STATUS "Columba: ${package} not found; what needs it is skipped "
                     "(COLUMBA_WITH_${dep}=OFF silences this)")
    endif()
  endif()
  set(COLUMBA_HAVE_${dep} ${have} PARENT_SCOPE)
endfunction()
columba_optional_dependency(CERES Ceres)
columba_optional_dependency(NLOPT NLopt)
columba_optional_dependency(GDAL GDAL)
columba_optional_dependency(OMPL ompl)
columba_optional_dependency(PAGMO pagmo)
# IPOPT ships no CMake package on Debian, only a pkg-config file (coinor-libipopt-dev).
set(COLUMBA_HAVE_IPOPT OFF)
if(COLUMBA_WITH_IPOPT)
  find_package(PkgConfig QUIET)
  if(PkgConfig_FOUND)
    pkg_check_modules(IPOPT QUIET IMPORTED_TARGET ipopt)
  endif()
  if(IPOPT_FOUND)
    set(COLUMBA_HAVE_IPOPT ON)
  else()
    message(STATUS "Columba: ipopt (pkg-config) not found; what needs it is skipped "
                   "(COLUMBA_WITH_IPOPT=OFF silences this)")
  endif()
endif()
# Only MPI's C interface is used (the project enables no C compiler, hence the CXX component
# without the deprecated C++ bindings).
set(MPI_CXX_SKIP_MPICXX ON CACHE BOOL "Skip the MPI C++ bindings")
columba_optional_dependency(MPI MPI COMPONENTS CXX)
# The viewer's page is bundled by esbuild under Node.js from apps/viewer/node_modules, which
# `./make.sh build` installs from the committed lock file (npm ci) before it configures.
set(COLUMBA_HAVE_VIEWER OFF)
if(COLUMBA_WITH_VIEWER)
  find_program(COLUMBA_NODE node)
  if(COLUMBA_NODE AND EXISTS ${PROJECT_SOURCE_DIR}/apps/viewer/node_modules/.bin/esbuild
     AND EXISTS ${PROJECT_SOURCE_DIR}/apps/viewer/node_modules/three/package.json)
    set(COLUMBA_HAVE_VIEWER ON)
  else()
    message(STATUS "Columba: the page of `columba view` is not bundled (node or "
                   "apps/viewer/node_modules missing: `./make.sh build` runs npm ci; "
                   "COLUMBA_WITH_VIEWER=OFF silences this)")
  endif()
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(ColumbaPython)
include(ColumbaPlugin)

add_subdirectory(framework)

add_subdirectory(framework/campaign)
# Missions: the front is always built, so that without GDAL and PROJ the commands that write or
# read a mission say that missions were not built. Rasters: only with GDAL.
add_subdirectory(framework/mission)
if(COLUMBA_HAVE_GDAL)
  add_subdirectory(framework/raster)
else()
  message(STATUS "Columba: framework/raster skipped (COLUMBA_WITH_GDAL is off or GDAL was not found)")
endif()

# The folders that need an optional dependency, and which one.
set(columba_needs_plugins/ceres CERES)
set(columba_needs_plugins/ipopt IPOPT)
set(columba_needs_plugins/nlopt NLOPT)
set(columba_needs_plugins/ompl OMPL)
set(columba_needs_plugins/pagmo PAGMO)
set(columba_needs_problems/spso_uav GDAL)
set(columba_needs_problems/uav_fleet GDAL)
set(columba_needs_problems/uav_path GDAL)

# Every plugin folder with a CMakeLists.txt builds itself; adding one needs no edit here.
file(GLOB columba_plugin_dirs LIST_DIRECTORIES true ${PROJECT_SOURCE_DIR}/plugins/*
     ${PROJECT_SOURCE_DIR}/problems/*)
list(SORT columba_plugin_dirs)
foreach(dir IN LISTS columba_plugin_dirs)
  file(RELATIVE_PATH folder ${PROJECT_SOURCE_DIR} ${dir})
  set(need ${columba_needs_${folder}})
  if(NOT EXISTS ${dir}/CMakeLists.txt)
    continue()
  elseif(need AND NOT COLUMBA_HAVE_${need})
    message(STATUS "Columba: ${folder} skipped (COLUMBA_WITH_${need} is off or its package was not found)")
  else()
    add_subdirectory(${dir})
  endif()
endforeach()

add_subdirectory(apps)

if(COLUMBA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

include(ColumbaPackage)

# columba_warnings on every target built here (libraries, plugins, programs, tests), including the
# folders added by the glob above, without each CMakeLists.txt having to ask for it. Build tree
# only: an exported static library (Columba::raster) would otherwise carry it into the package.
function(columba_link_warnings dir)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(target IN LISTS targets)
    get_target_property(type ${target} TYPE)
    if(type MATCHES "^(STATIC_LIBRARY|SHARED_LIBRARY|MODULE_LIBRARY|OBJECT_LIBRARY|EXECUTABLE)$")
      target_link_libraries(${target} PRIVATE $<BUILD_INTERFACE:columba_warnings>)
    endif()
  endforeach()
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(subdir IN LISTS subdirs)
    columba_link_warnings(${subdir})
  endforeach()
endfunction()
columba_link_warnings(${PROJECT_SOURCE_DIR})
