# The out-of-tree SDK test: install this build into a prefix inside the build tree, build
# examples/third_party_problem and examples/third_party_solver against it as a third party would,
# and run them through the installed CLI beside the bundled plugins. Each check is a ctest case
# (label sdk); fixtures order them, so `ctest -R sdk_pipeline` installs and builds first.
#
# The install step installs the whole build: run it after a full build (as ./make.sh test does).

add_library(columba_sdk_wrong_abi MODULE wrong_abi_plugin.cpp)
target_include_directories(columba_sdk_wrong_abi PRIVATE ${PROJECT_SOURCE_DIR}/framework/include)
set_target_properties(columba_sdk_wrong_abi PROPERTIES
  PREFIX ""
  OUTPUT_NAME columba_wrong_abi
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/wrong_abi)

find_program(COLUMBA_PKG_CONFIG NAMES pkg-config pkgconf)

set(sdk_work ${CMAKE_CURRENT_BINARY_DIR}/work)
# A third-party plugin must be built with the flags that decide Eigen's allocator and layout as
# libcolumba was (docs/plugins.md, "Flags that must match"): under ./make.sh sanitize, the
# sanitizer flags.
string(JOIN " " sdk_extra_flags ${COLUMBA_SANITIZE_FLAGS})
# columba_sdk_test(STEP [SETUP fixture...] [REQUIRES fixture...]): one step of sdk_test.cmake.
function(columba_sdk_test step)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SETUP;REQUIRES")
  add_test(NAME sdk_${step}
    COMMAND ${CMAKE_COMMAND} -DSTEP=${step} -DBINARY_DIR=${PROJECT_BINARY_DIR}
            -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK=${sdk_work} -DCXX=${CMAKE_CXX_COMPILER}
            -DGENERATOR=${CMAKE_GENERATOR} -DPKG_CONFIG=${COLUMBA_PKG_CONFIG}
            -DWRONG_ABI_DIR=${CMAKE_CURRENT_BINARY_DIR}/wrong_abi
            "-DEXTRA_CXX_FLAGS=${sdk_extra_flags}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/sdk_test.cmake)
  set_tests_properties(sdk_${step} PROPERTIES LABELS sdk TIMEOUT 300
    FIXTURES_SETUP "${arg_SETUP}" FIXTURES_REQUIRED "${arg_REQUIRES}")
endfunction()

columba_sdk_test(install SETUP columba_sdk_prefix)
columba_sdk_test(installed_cli REQUIRES columba_sdk_prefix)
columba_sdk_test(abi_refused REQUIRES columba_sdk_prefix)
columba_sdk_test(forwarding_headers REQUIRES columba_sdk_prefix)
columba_sdk_test(build_examples REQUIRES columba_sdk_prefix SETUP columba_sdk_examples)
columba_sdk_test(no_build_type REQUIRES columba_sdk_prefix)
foreach(step examples_listed solver_on_sphere aoqpio_on_problem pipeline)
  columba_sdk_test(${step} REQUIRES columba_sdk_prefix columba_sdk_examples)
endforeach()
if(COLUMBA_PKG_CONFIG)
  columba_sdk_test(pkg_config REQUIRES columba_sdk_prefix)
endif()
