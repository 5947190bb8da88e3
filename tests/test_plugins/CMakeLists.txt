# Plugins built only for the tests, one folder per case under tests/plugins of the build tree and
# never in the real plugin folder (lib/columba/plugins), so that `columba plugins` and the bundled
# registry never see them. The framework and CLI tests point a Registry or COLUMBA_PLUGIN_PATH at
# one case folder at a time; they depend on the one target columba_test_plugins.
#
#   probes/     random_search and far_corner solvers (probe_solvers.hpp)
#   faulty/     the problems throwing, nan_cost and inf_cost (faulty.cpp)
#   abi/        a plugin claiming ABI version 999
#   eigen/      a plugin built with EIGEN_MAX_ALIGN_BYTES=32 (other Eigen settings than libcolumba)
#   duplicate/  two libraries both defining the solver "twin"
#   broken/     a text file named broken.so, an ELF cut after its 64-byte header, a library
#               without descriptor, a plugin whose descriptor throws, and one sound plugin
#   truncated/  a plugin cut after 4 KiB: intact program headers whose segments run past the end
#               of the file (glibc's dlopen dies of SIGBUS on it unless the registry checks first)
#   misdeclared/  a plugin whose solver declares an option twice
set(root ${PROJECT_BINARY_DIR}/tests/plugins)

add_custom_target(columba_test_plugins)

function(columba_test_plugin name folder)
  columba_add_plugin(test_${name} SOURCES ${ARGN} NO_INSTALL OUTPUT_DIRECTORY ${root}/${folder})
  add_dependencies(columba_test_plugins columba_plugin_test_${name})
endfunction()

columba_test_plugin(probes probes probes.cpp)
columba_test_plugin(faulty faulty faulty.cpp)
columba_test_plugin(abi_mismatch abi abi_mismatch.cpp)
columba_test_plugin(eigen_mismatch eigen eigen_mismatch.cpp)
target_compile_definitions(columba_plugin_test_eigen_mismatch PRIVATE EIGEN_MAX_ALIGN_BYTES=32)
columba_test_plugin(twin_a duplicate twin_a.cpp)
columba_test_plugin(twin_b duplicate twin_b.cpp)
columba_test_plugin(survivor broken survivor.cpp)
columba_test_plugin(throwing_descriptor broken throwing_descriptor.cpp)
columba_test_plugin(misdeclared misdeclared misdeclared.cpp)

add_library(columba_test_not_a_plugin MODULE not_a_plugin.cpp)
set_target_properties(columba_test_not_a_plugin PROPERTIES
  PREFIX "" OUTPUT_NAME not_a_plugin LIBRARY_OUTPUT_DIRECTORY ${root}/broken)
add_dependencies(columba_test_plugins columba_test_not_a_plugin)

# Cut copies of a sound plugin (dd: CMake cannot write a byte prefix of a file by itself).
set(broken_files ${root}/broken/broken.so ${root}/broken/truncated.so ${root}/truncated/truncated.so)
add_custom_command(
  OUTPUT ${broken_files}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${root}/broken ${root}/truncated
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/broken.so.txt ${root}/broken/broken.so
  COMMAND dd if=$<TARGET_FILE:columba_plugin_test_survivor> of=${root}/broken/truncated.so
          bs=64 count=1 status=none
  COMMAND dd if=$<TARGET_FILE:columba_plugin_test_survivor> of=${root}/truncated/truncated.so
          bs=4096 count=1 status=none
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/broken.so.txt columba_plugin_test_survivor
  COMMENT "Writing the broken test plugins"
  VERBATIM)
add_custom_target(columba_test_broken_files DEPENDS ${broken_files})
add_dependencies(columba_test_plugins columba_test_broken_files)
