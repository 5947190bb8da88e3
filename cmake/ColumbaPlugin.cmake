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
#
# Optimisation: a single-configuration build without CMAKE_BUILD_TYPE compiles with no -O flag
# at all (-O0), which makes a plugin's cost, called millions of times a run, many times slower.
# There the plugin gets the flags of the framework's Release build (COLUMBA_PLUGIN_DEFAULT_FLAGS,
# set by ColumbaConfig.cmake: -O3 -DNDEBUG with GCC and Clang); a build type the project sets,
# Debug included, is left alone.
#
# The plugin index: after each link, `columba plugins index` writes columba_<NAME>.so.index.json
# beside the plugin (the names it provides, its size and time), and the install rule writes the
# installed file's entry beside it, so that a command opens only the plugins it uses (a file
# without a matching entry is opened at every start, as before). The indexer is the tree's own
# `columba` in the tree, Columba_EXECUTABLE for a third party; without either, no entry is
# written.
function(columba_add_plugin name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "NO_INSTALL" "OUTPUT_DIRECTORY" "SOURCES;LIBRARIES")
  if(NOT arg_SOURCES)
    message(FATAL_ERROR "columba_add_plugin(${name}): no SOURCES given")
  endif()
  set(target columba_plugin_${name})
  add_library(${target} MODULE ${arg_SOURCES})
  target_link_libraries(${target} PRIVATE Columba::framework ${arg_LIBRARIES})
  if(NOT CMAKE_CONFIGURATION_TYPES AND NOT CMAKE_BUILD_TYPE AND COLUMBA_PLUGIN_DEFAULT_FLAGS)
    separate_arguments(default_flags UNIX_COMMAND "${COLUMBA_PLUGIN_DEFAULT_FLAGS}")
    target_compile_options(${target} PRIVATE ${default_flags})
  endif()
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
  _columba_index_plugin(${target} "${arg_NO_INSTALL}")
endfunction()

# The index entry of a plugin target: written after each link, rewritten for the installed file.
function(_columba_index_plugin target no_install)
  if(DEFINED COLUMBA_PLUGIN_OUTPUT_DIR)
    # In the tree (apps/ defines the target later; both resolve when the build is generated).
    set(indexer $<TARGET_FILE:columba>)
    add_dependencies(${target} columba)
  elseif(DEFINED Columba_EXECUTABLE)
    set(indexer ${Columba_EXECUTABLE})
  else()
    return()
  endif()
  add_custom_command(TARGET ${target} POST_BUILD
    COMMAND ${indexer} plugins index $<TARGET_FILE:${target}>
    COMMENT "Indexing plugin ${target}" VERBATIM)
  if(no_install OR NOT DEFINED COLUMBA_PLUGIN_INSTALL_DIR)
    return()
  endif()
  # At install time the installed copy has its own size and time (and RPATH): the build entry's
  # components with the installed file's stamp. Read in the install script, so that
  # `cmake --install --prefix` and DESTDIR are honoured.
  set(destination ${COLUMBA_PLUGIN_INSTALL_DIR})
  install(CODE "
    set(_dir \"${destination}\")
    if(NOT IS_ABSOLUTE \"\${_dir}\")
      set(_dir \"\${CMAKE_INSTALL_PREFIX}/\${_dir}\")
    endif()
    set(_so \"\$ENV{DESTDIR}\${_dir}/$<TARGET_FILE_NAME:${target}>\")
    set(_built \"$<TARGET_FILE:${target}>.index.json\")
    if(EXISTS \"\${_built}\" AND EXISTS \"\${_so}\")
      file(READ \"\${_built}\" _entry)
      file(SIZE \"\${_so}\" _size)
      file(TIMESTAMP \"\${_so}\" _mtime \"%s\" UTC)
      string(JSON _entry SET \"\${_entry}\" size \"\${_size}\")
      string(JSON _entry SET \"\${_entry}\" mtime \"\${_mtime}\")
      file(WRITE \"\${_so}.index.json\" \"\${_entry}\\n\")
      message(STATUS \"Indexed: \${_so}\")
    endif()")
endfunction()
