# The Python module's tests (pytest), one ctest case per file, run by the interpreter the module
# was built for with the build tree's package first on its path and no plugin path set: the
# module must find its plugins by itself.
file(GLOB columba_python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(test_file IN LISTS columba_python_tests)
  get_filename_component(name ${test_file} NAME_WE)
  add_test(NAME python.${name}
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python.${name} PROPERTIES
    TIMEOUT 120
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;COLUMBA_PLUGIN_PATH=;COLUMBA_CLI=${PROJECT_BINARY_DIR}/bin/columba;COLUMBA_SOURCE_DIR=${PROJECT_SOURCE_DIR};MPLBACKEND=Agg")
endforeach()

# The installed module, once tests/sdk has installed this build into its prefix.
set(columba_sdk_prefix ${PROJECT_BINARY_DIR}/tests/sdk/work/prefix)
add_test(NAME python.installed
         COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                 ${CMAKE_CURRENT_SOURCE_DIR}/installed_check.py
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(python.installed PROPERTIES
  TIMEOUT 120 FIXTURES_REQUIRED columba_sdk_prefix
  ENVIRONMENT "PYTHONPATH=${columba_sdk_prefix}/${COLUMBA_PYTHON_INSTALL_DIR};PYTHONDONTWRITEBYTECODE=1;COLUMBA_PLUGIN_PATH=;PREFIX=${columba_sdk_prefix}")
