# columba_add_plugin(NAME SOURCES src... [LIBRARIES lib...] [NO_INSTALL] [OUTPUT_DIRECTORY dir])
#
# Builds a Columba plugin: a MODULE library named columba_<NAME>.so with hidden symbol visibility
# (only the descriptor the COLUMBA_PLUGIN macro exports is visible), linked against
# Columba::framework, written to the plugin folder the CLI scans and installed beside the bundled
# plugins. The same function serves the Columba tree and third parties (find_package(Columba)):
# outside the tree the module is written to the current build folder (point COLUMBA_PLUGIN_PATH
# there) and installed to COLUMBA_PLUGIN_INSTALL_DIR, which ColumbaConfig.cmake sets to the
# project's own ${CMAKE_INSTALL_LIBDIR}/columba/plugins unless the project sets it first.
function(columba_add_plugin name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "NO_INSTALL" "OUTPUT_DIRECTORY" "SOURCES;LIBRARIES")
  if(NOT arg_SOURCES)
    message(FATAL_ERROR "columba_add_plugin(${name}): no SOURCES given")
  endif()
  set(target columba_plugin_${name})
  add_library(${target} MODULE ${arg_SOURCES})
  target_link_libraries(${target} PRIVATE Columba::framework ${arg_LIBRARIES})
  if(NOT arg_OUTPUT_DIRECTORY)
    if(DEFINED COLUMBA_PLUGIN_OUTPUT_DIR)
      set(arg_OUTPUT_DIRECTORY ${COLUMBA_PLUGIN_OUTPUT_DIR})
    else()
      set(arg_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    endif()
  endif()
  set_target_properties(${target} PROPERTIES
    PREFIX ""
    OUTPUT_NAME columba_${name}
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    LIBRARY_OUTPUT_DIRECTORY ${arg_OUTPUT_DIRECTORY})
  # A bundled plugin finds libcolumba two folders up; a third party's also in Columba's own libdir
  # (COLUMBA_PLUGIN_RUNTIME_DIR, set by ColumbaConfig.cmake), wherever it installs.
  set(rpath "$ORIGIN/../..")
  if(DEFINED COLUMBA_PLUGIN_RUNTIME_DIR)
    list(APPEND rpath ${COLUMBA_PLUGIN_RUNTIME_DIR})
  endif()
  set_target_properties(${target} PROPERTIES INSTALL_RPATH "${rpath}")
  if(NOT arg_NO_INSTALL AND DEFINED COLUMBA_PLUGIN_INSTALL_DIR)
    install(TARGETS ${target} LIBRARY DESTINATION ${COLUMBA_PLUGIN_INSTALL_DIR})
  endif()
endfunction()
