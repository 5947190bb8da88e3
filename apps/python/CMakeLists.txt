# The Python module `columba`: a package folder python/columba/ in the build tree (its .py files
# and the compiled _columba extension), installed under the prefix's Python site-packages. The
# extension links libcolumba by a relative RPATH, so the registry finds the plugins beside
# libcolumba (<libdir>/columba/plugins) in both trees, with no environment variable.

# Debian's layout (lib/python3/dist-packages) when the interpreter has it, its default scheme's
# otherwise; relative to the prefix.
execute_process(
  COMMAND ${Python_EXECUTABLE} -c
          "import sysconfig; s = 'deb_system' if 'deb_system' in sysconfig.get_scheme_names() else sysconfig.get_default_scheme(); print(sysconfig.get_path('platlib', s, {'base': '', 'platbase': ''}).lstrip('/'))"
  OUTPUT_VARIABLE columba_python_site OUTPUT_STRIP_TRAILING_WHITESPACE)
set(COLUMBA_PYTHON_INSTALL_DIR ${columba_python_site} CACHE STRING
    "Where the columba package is installed, relative to the prefix")
set(COLUMBA_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/columba)

# NO_EXTRAS: no link-time optimisation (the calls that matter go into libcolumba) and no strip.
pybind11_add_module(columba_python MODULE NO_EXTRAS
  src/ask_tell.cpp
  src/asked_problem.cpp
  src/campaign_bindings.cpp
  src/convert.cpp
  src/fitness_layout.cpp
  src/errors.cpp
  src/handoff.cpp
  src/module.cpp
  src/problem_bindings.cpp
  src/python_problem.cpp
  src/registry_bindings.cpp
  src/run_bindings.cpp
  src/run_spec.cpp)
target_link_libraries(columba_python PRIVATE Columba::framework Columba::campaign
                      $<BUILD_INTERFACE:columba_internal>)
file(RELATIVE_PATH columba_python_to_lib /prefix/${COLUMBA_PYTHON_INSTALL_DIR}/columba
     /prefix/${CMAKE_INSTALL_LIBDIR})
set_target_properties(columba_python PROPERTIES
  OUTPUT_NAME _columba
  LIBRARY_OUTPUT_DIRECTORY ${COLUMBA_PYTHON_PACKAGE_DIR}
  INSTALL_RPATH "$ORIGIN/${columba_python_to_lib}")

# The pure-Python half, copied beside the extension whenever it changes.
set(columba_python_sources __init__.py _ask_tell.py _bounds.py _campaign.py _minimize.py _result.py)
set(columba_python_copies "")
foreach(source IN LISTS columba_python_sources)
  add_custom_command(
    OUTPUT ${COLUMBA_PYTHON_PACKAGE_DIR}/${source}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/columba/${source}
            ${COLUMBA_PYTHON_PACKAGE_DIR}/${source}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/columba/${source})
  list(APPEND columba_python_copies ${COLUMBA_PYTHON_PACKAGE_DIR}/${source})
endforeach()
add_custom_target(columba_python_package ALL DEPENDS ${columba_python_copies})
add_dependencies(columba_python columba_python_package)

install(TARGETS columba_python LIBRARY DESTINATION ${COLUMBA_PYTHON_INSTALL_DIR}/columba)
install(FILES ${columba_python_copies} DESTINATION ${COLUMBA_PYTHON_INSTALL_DIR}/columba)
