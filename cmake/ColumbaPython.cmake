# The Python module's dependencies: COLUMBA_HAVE_PYTHON is on when COLUMBA_WITH_PYTHON is, Debian's
# Python 3 with its numpy and pybind11 are found, and this is not the sanitizer build.
#
# Python_EXECUTABLE defaults to Debian's /usr/bin/python3: the python3 first on PATH may be
# another one (a pyenv build, as on the CI machines) without Debian's numpy, pytest and SciPy.
# The sanitizer build leaves the module out: the interpreter that would load it is not
# instrumented, so AddressSanitizer could not run inside it; the evaluator's batch path the module
# relies on is covered there by tests/framework.
set(COLUMBA_HAVE_PYTHON OFF)
if(COLUMBA_WITH_PYTHON AND COLUMBA_SANITIZE)
  message(STATUS "Columba: the Python module is not built with COLUMBA_SANITIZE (the interpreter is not instrumented)")
elseif(COLUMBA_WITH_PYTHON)
  if(EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
  endif()
  find_package(Python 3.8 COMPONENTS Interpreter Development.Module NumPy QUIET)
  if(Python_FOUND)
    find_package(pybind11 2.6 CONFIG QUIET)
  endif()
  if(Python_FOUND AND pybind11_FOUND)
    set(COLUMBA_HAVE_PYTHON ON)
    message(STATUS "Columba: Python module for ${Python_EXECUTABLE} (${Python_VERSION}, numpy ${Python_NumPy_VERSION})")
  else()
    message(STATUS "Columba: Python 3 with numpy (python3-dev python3-numpy) or pybind11 "
                   "(pybind11-dev) not found; the Python module is skipped "
                   "(COLUMBA_WITH_PYTHON=OFF silences this)")
  endif()
endif()
