# One step of the out-of-tree SDK test (see CMakeLists.txt beside this file), run as
#   cmake -DSTEP=<step> -DBINARY_DIR=... -DSOURCE_DIR=... -DWORK=... -DCXX=... -DGENERATOR=...
#         [-DPKG_CONFIG=...] [-DWRONG_ABI_DIR=...] [-DEXTRA_CXX_FLAGS="..."] -P sdk_test.cmake
#
# EXTRA_CXX_FLAGS: flags the third-party builds add to compiling and linking (the sanitizer build's).
#
# Everything runs from the installed prefix WORK/prefix, as a third party would: the installed CLI,
# find_package(Columba) from the installed package, pkg-config from the installed columba.pc.

cmake_minimum_required(VERSION 3.20)

set(PREFIX ${WORK}/prefix)
set(COLUMBA ${PREFIX}/bin/columba)
set(EXAMPLES third_party_problem third_party_solver)
set(PLUGIN_third_party_problem pressure_vessel)
set(PLUGIN_third_party_solver one_plus_one_es)
set(EXAMPLES_PATH ${WORK}/third_party_problem-build:${WORK}/third_party_solver-build)

function(fail)
  string(JOIN "" message ${ARGN})
  message(FATAL_ERROR "sdk test, step ${STEP}: ${message}")
endfunction()

# Runs a command; fails with its output unless it exits with 0. OUTPUT receives stdout.
function(run_checked)
  cmake_parse_arguments(PARSE_ARGV 0 arg "" "OUTPUT" "COMMAND")
  execute_process(COMMAND ${arg_COMMAND} RESULT_VARIABLE status OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    list(JOIN arg_COMMAND " " text)
    fail("`${text}` exited with ${status}\n--- stdout\n${out}\n--- stderr\n${err}")
  endif()
  if(arg_OUTPUT)
    set(${arg_OUTPUT} "${out}" PARENT_SCOPE)
  endif()
endfunction()

function(expect_contains text needle)
  string(FIND "${text}" "${needle}" at)
  if(at EQUAL -1)
    fail("expected '${needle}' in:\n${text}")
  endif()
endfunction()

function(expect_absent text needle)
  string(FIND "${text}" "${needle}" at)
  if(NOT at EQUAL -1)
    fail("did not expect '${needle}' in:\n${text}")
  endif()
endfunction()

function(expect_exists path)
  if(NOT EXISTS ${path})
    fail("${path} is missing")
  endif()
endfunction()

# `columba run ... --json FILE` with one thread; JSON receives the run record.
function(run_record json_var)
  set(file ${WORK}/run-${STEP}.json)
  file(REMOVE ${file})
  run_checked(COMMAND ${COLUMBA} run ${ARGN} --threads 1 --json ${file})
  file(READ ${file} json)
  set(${json_var} "${json}" PARENT_SCOPE)
endfunction()

function(expect_less json key limit)
  string(JSON value GET "${json}" ${key})
  if(NOT value LESS limit)
    fail("${key} = ${value}, expected < ${limit}")
  endif()
endfunction()

function(installed_abi_version out_var)
  file(STRINGS ${PREFIX}/include/columba/abi.hpp line REGEX "^#define COLUMBA_ABI_VERSION ")
  string(REGEX REPLACE "^#define COLUMBA_ABI_VERSION ([0-9]+)$" "\\1" version "${line}")
  set(${out_var} ${version} PARENT_SCOPE)
endfunction()

# --- the steps ---

function(step_install)
  file(REMOVE_RECURSE ${PREFIX})
  run_checked(COMMAND ${CMAKE_COMMAND} --install ${BINARY_DIR} --prefix ${PREFIX})
  foreach(file include/columba/columba.hpp include/columba/abi.hpp lib/libcolumba.so bin/columba
               lib/cmake/Columba/ColumbaConfig.cmake lib/cmake/Columba/ColumbaConfigVersion.cmake
               lib/cmake/Columba/ColumbaTargets.cmake lib/cmake/Columba/ColumbaPlugin.cmake
               lib/pkgconfig/columba.pc lib/columba/plugins/columba_pso.so
               lib/columba/plugins/columba_benchmarks.so)
    expect_exists(${PREFIX}/${file})
  endforeach()
endfunction()

# The installed CLI finds the installed plugins with no environment variable, and through its own
# RUNPATH the installed libcolumba (the build tree's would search the build tree's plugins).
function(step_installed_cli)
  unset(ENV{COLUMBA_PLUGIN_PATH})
  run_checked(COMMAND ${COLUMBA} plugins OUTPUT listing)
  foreach(name pso aoqpio sphere)
    expect_contains("${listing}" "${name} ")
  endforeach()
  expect_contains("${listing}" "Searched: ${PREFIX}/lib/columba/plugins\n")
  expect_absent("${listing}" "failed to load")
endfunction()

function(step_build_examples)
  set(third_party_prefix ${WORK}/third_party_prefix)
  file(REMOVE_RECURSE ${third_party_prefix})
  foreach(example IN LISTS EXAMPLES)
    set(build ${WORK}/${example}-build)
    file(REMOVE_RECURSE ${build})
    run_checked(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/${example} -B ${build}
                        -G ${GENERATOR} -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CXX}
                        "-DCMAKE_CXX_FLAGS=-Wall -Wextra -Wpedantic -Werror ${EXTRA_CXX_FLAGS}"
                        "-DCMAKE_MODULE_LINKER_FLAGS=${EXTRA_CXX_FLAGS}"
                        -DCMAKE_PREFIX_PATH=${PREFIX} -DCMAKE_INSTALL_PREFIX=${third_party_prefix})
    run_checked(COMMAND ${CMAKE_COMMAND} --build ${build})
    run_checked(COMMAND ${CMAKE_COMMAND} --install ${build})
    set(file columba_${PLUGIN_${example}}.so)
    expect_exists(${build}/${file})
    # A third party installs into its own prefix by default, not into Columba's.
    expect_exists(${third_party_prefix}/lib/columba/plugins/${file})
  endforeach()
endfunction()

function(step_examples_listed)
  set(ENV{COLUMBA_PLUGIN_PATH} ${EXAMPLES_PATH})
  run_checked(COMMAND ${COLUMBA} plugins OUTPUT listing)
  foreach(example IN LISTS EXAMPLES)
    expect_contains("${listing}" "${PLUGIN_${example}} ")
    expect_contains("${listing}" "columba_${PLUGIN_${example}}.so")
  endforeach()
  expect_absent("${listing}" "failed to load")
  run_checked(COMMAND ${COLUMBA} plugins show pressure_vessel OUTPUT shown)
  expect_contains("${shown}" "thickness")
  expect_contains("${shown}" "continuous | discrete")
endfunction()

# (1+1)-ES converges linearly on a sphere: in 10 dimensions, to its min_sigma (and a cost far below
# 1e-12) in about 1500 evaluations.
function(step_solver_on_sphere)
  set(ENV{COLUMBA_PLUGIN_PATH} ${EXAMPLES_PATH})
  run_record(record --problem sphere --problem-opt dim=10 --solver one_plus_one_es --seed 1)
  expect_less("${record}" best_cost 1e-12)
  string(JSON reason GET "${record}" stop_reason)
  if(NOT reason STREQUAL "converged")
    fail("one_plus_one_es stopped for '${reason}', expected 'converged'")
  endif()
endfunction()

function(expect_feasible json)
  string(JSON feasible GET "${json}" report feasible)
  if(NOT feasible)
    fail("the best design is infeasible: ${json}")
  endif()
endfunction()

# The best known cost with continuous thicknesses is 5885.3328. AOQPIO's defaults end within 4% of
# it on seeds 1 to 8 (exactly on it for two), so the limit is 5% above: 6179.60.
function(step_aoqpio_on_problem)
  set(ENV{COLUMBA_PLUGIN_PATH} ${EXAMPLES_PATH})
  run_record(record --problem pressure_vessel --solver aoqpio --seed 1)
  expect_less("${record}" best_cost 6179.60)
  expect_feasible("${record}")
endfunction()

# A bundled swarm, then the third-party refiner from its best point: the refiner must improve on
# what it was given (from a random start it could not, at this step size) and end feasible within
# 2% of the best known cost (6003.04).
function(step_pipeline)
  set(ENV{COLUMBA_PLUGIN_PATH} ${EXAMPLES_PATH})
  run_record(record --problem pressure_vessel --solver "pso -> one_plus_one_es" --seed 1
                    --solver-opt one_plus_one_es.sigma=0.01)
  string(JSON stages LENGTH "${record}" stages)
  string(JSON second GET "${record}" stages 1 solver)
  if(NOT stages EQUAL 2 OR NOT second STREQUAL "one_plus_one_es")
    fail("expected the stages pso, one_plus_one_es: ${record}")
  endif()
  string(JSON cost_in GET "${record}" stages 1 cost_in)
  expect_less("${record}" "stages;1;cost_out" ${cost_in})
  expect_less("${record}" best_cost 6003.04)
  expect_feasible("${record}")
endfunction()

# A project that sets no build type still gets an optimised plugin (the framework's Release flags,
# cmake/ColumbaPlugin.cmake), and the plugin's GoogleTest program that docs/plugins.md shows
# ("Testing a plugin") builds against the installed SDK and passes.
function(step_no_build_type)
  set(build ${WORK}/no-build-type-build)
  file(REMOVE_RECURSE ${build})
  run_checked(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/third_party_problem -B ${build}
                      -G ${GENERATOR} -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_EXPORT_COMPILE_COMMANDS=ON
                      -DPRESSURE_VESSEL_TESTS=ON
                      "-DCMAKE_CXX_FLAGS=-Wall -Wextra -Wpedantic -Werror ${EXTRA_CXX_FLAGS}"
                      "-DCMAKE_MODULE_LINKER_FLAGS=${EXTRA_CXX_FLAGS}"
                      "-DCMAKE_EXE_LINKER_FLAGS=${EXTRA_CXX_FLAGS}" -DCMAKE_PREFIX_PATH=${PREFIX}
              OUTPUT configured)
  expect_contains("${configured}" "Columba: no CMAKE_BUILD_TYPE")
  file(READ ${build}/compile_commands.json commands)
  string(JSON count LENGTH "${commands}")
  math(EXPR last "${count} - 1")
  set(plugin_command "")
  foreach(i RANGE ${last})
    string(JSON file GET "${commands}" ${i} file)
    if(file MATCHES "/pressure_vessel\\.cpp$")
      string(JSON plugin_command GET "${commands}" ${i} command)
    endif()
  endforeach()
  if(NOT plugin_command MATCHES " -O[23]( |$)")
    fail("the plugin is compiled without -O2 or -O3: '${plugin_command}'")
  endif()
  run_checked(COMMAND ${CMAKE_COMMAND} --build ${build})
  run_checked(COMMAND ${build}/pressure_vessel_test OUTPUT tested)
  expect_contains("${tested}" "[  PASSED  ] 2 tests.")
endfunction()

# A library built against another plugin ABI is refused by name, with both versions.
function(step_abi_refused)
  installed_abi_version(host)
  math(EXPR other "${host} + 1")
  set(ENV{COLUMBA_PLUGIN_PATH} ${WRONG_ABI_DIR})
  run_checked(COMMAND ${COLUMBA} plugins OUTPUT listing)
  expect_contains("${listing}" "${WRONG_ABI_DIR}/columba_wrong_abi.so")
  expect_contains("${listing}" "built against plugin ABI version ${other}")
  expect_contains("${listing}" "has ABI version ${host}")
endfunction()

# Code that includes an installed header kept for one more version outside the SDK still builds
# with the third-party flags, and hears where the header went.
function(step_forwarding_headers)
  set(program ${WORK}/forwarding_headers)
  separate_arguments(extra UNIX_COMMAND "${EXTRA_CXX_FLAGS}")
  execute_process(COMMAND ${CXX} -std=c++20 -Wall -Wextra -Wpedantic -Werror ${extra}
                          -I${PREFIX}/include ${SOURCE_DIR}/tests/sdk/forwarding_headers.cpp
                          -L${PREFIX}/lib -lcolumba -Wl,-rpath,${PREFIX}/lib -o ${program}
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    fail("forwarding_headers.cpp did not build (${status}):\n${out}\n${err}")
  endif()
  foreach(header text_file sibling_library)
    expect_contains("${err}" "columba/${header}.hpp is not part of the Columba SDK")
  endforeach()
  run_checked(COMMAND ${program})
endfunction()

# A plugin built with the compiler and pkg-config alone, as docs/plugins.md shows, loads too.
function(step_pkg_config)
  set(ENV{PKG_CONFIG_PATH} ${PREFIX}/lib/pkgconfig)
  run_checked(COMMAND ${PKG_CONFIG} --cflags --libs columba OUTPUT flags)
  run_checked(COMMAND ${PKG_CONFIG} --variable=plugindir columba OUTPUT plugindir)
  string(STRIP "${plugindir}" plugindir)
  file(REAL_PATH ${plugindir} plugindir)
  if(NOT plugindir STREQUAL "${PREFIX}/lib/columba/plugins")
    fail("pkg-config's plugindir is ${plugindir}, expected ${PREFIX}/lib/columba/plugins")
  endif()
  separate_arguments(flags UNIX_COMMAND "${flags} ${EXTRA_CXX_FLAGS}")
  set(out ${WORK}/pkg-config/columba_one_plus_one_es.so)
  file(REMOVE_RECURSE ${WORK}/pkg-config)
  file(MAKE_DIRECTORY ${WORK}/pkg-config)
  run_checked(COMMAND ${CXX} -std=c++20 -O2 -fPIC -shared -fvisibility=hidden
                      -fvisibility-inlines-hidden -Wall -Wextra -Werror
                      ${SOURCE_DIR}/examples/third_party_solver/one_plus_one_es.cpp ${flags}
                      -o ${out})
  # The recipe gives the plugin a RUNPATH: ldd resolves libcolumba without LD_LIBRARY_PATH.
  unset(ENV{LD_LIBRARY_PATH})
  run_checked(COMMAND ldd ${out} OUTPUT linked)
  if(linked MATCHES "not found")
    fail("ldd ${out} finds not every library:\n${linked}")
  endif()
  expect_contains("${linked}" "libcolumba.so.0 => ${PREFIX}/lib")
  set(ENV{COLUMBA_PLUGIN_PATH} ${WORK}/pkg-config)
  run_checked(COMMAND ${COLUMBA} plugins show one_plus_one_es OUTPUT shown)
  expect_contains("${shown}" "file: ${out}")
endfunction()

if(NOT COMMAND step_${STEP})
  fail("unknown step '${STEP}'")
endif()
cmake_language(CALL step_${STEP})
