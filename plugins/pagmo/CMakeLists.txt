# The `pagmo:` family: pagmo 2's single-objective algorithms (Debian's libpagmo-dev 2.18) as
# solvers, one library, one algorithm table.
#
# ABI: Debian builds libpagmo for baseline x86-64, and pagmo's public headers (cmaes, xnes) hold
# Eigen members whose layout and alignment follow the instruction set a file is compiled for. A
# plugin built with wider vector flags than the library disagrees with it about those objects
# (pagmo's cmaes crashed so in an earlier measurement), so this folder adds no architecture flag
# and nothing here may; tests/plugins/pagmo runs cmaes to keep it so.
find_package(pagmo QUIET)
if(NOT pagmo_FOUND)
  message(STATUS "Columba: pagmo not found; plugins/pagmo skipped (apt-get install libpagmo-dev)")
  return()
endif()

columba_add_plugin(pagmo
  SOURCES
    plugin.cpp
    algorithms.cpp
    pagmo_solver.cpp
    link.cpp
  LIBRARIES Pagmo::pagmo)
# Never unloaded: libpagmo and the TBB it links keep process-wide threads and state; unloading this
# plugin (and with them) before exit left a thread running unmapped code (a SIGSEGV after every
# xnes run, seen in gdb), as OMPL's process-wide state does for plugins/ompl.
target_link_options(columba_plugin_pagmo PRIVATE -Wl,-z,nodelete)
