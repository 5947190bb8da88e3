# columba_add_plugin(NAME SOURCES src... [LIBRARIES lib...] [NO_INSTALL] [OUTPUT_DIRECTORY dir])
#
# Builds a Columba plugin: a MODULE library named columba_<NAME>.so with hidden symbol visibility
# (only the descriptor the COLUMBA_PLUGIN macro exports is visible), linked against
# Columba::framework. The same function serves the Columba tree and third parties
# (find_package(Columba)):
#   in the tree  written to COLUMBA_PLUGIN_OUTPUT_DIR (<build>/lib/columba/plugins, the folder
#                beside the build's libcolumba that the registry scans first) and installed to
#                COLUMBA_PLUGIN_INSTALL_DIR (<prefix>/lib/columba/plugins, beside the installed
#                libcolumba, scanned the same way);
#   third party  written to the current build folder (point COLUMBA_PLUGIN_PATH there) and
#                installed to COLUMBA_PLUGIN_INSTALL_DIR, which ColumbaConfig.cmake sets to the
#                project's own ${CMAKE_INSTALL_LIBDIR}/columba/plugins (not scanned unless named
#                in COLUMBA_PLUGIN_PATH) unless the project sets it first, e.g. to
#                ${Columba_PLUGIN_DIR} to install beside the bundled plugins.
# OUTPUT_DIRECTORY overrides where it is written; NO_INSTALL skips the install rule.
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
  # RUNPATH once installed: $ORIGIN/../.. is <prefix>/lib for a plugin installed beside the
  # bundled ones (relocatable); a third party's also names Columba's own libdir, absolute
  # (COLUMBA_PLUGIN_RUNTIME_DIR, set by ColumbaConfig.cmake), so it finds libcolumba wherever the
  # plugin is installed.
  set(rpath "$ORIGIN/../..")
  if(DEFINED COLUMBA_PLUGIN_RUNTIME_DIR)
    list(APPEND rpath ${COLUMBA_PLUGIN_RUNTIME_DIR})
  endif()
  set_target_properties(${target} PROPERTIES INSTALL_RPATH "${rpath}")
  if(NOT arg_NO_INSTALL AND DEFINED COLUMBA_PLUGIN_INSTALL_DIR)
    install(TARGETS ${target} LIBRARY DESTINATION ${COLUMBA_PLUGIN_INSTALL_DIR})
  endif()
endfunction()
