# The `ompl:` family: OMPL's optimising geometric planners on a problem's path form, one library,
# one planner table. OMPL 1.5 (Debian's libompl-dev) ships a config file with variables only, no
# imported target; its headers pull in Boost and Eigen, so nothing here adds architecture flags.
find_package(ompl QUIET)
if(NOT ompl_FOUND AND NOT OMPL_FOUND)
  message(STATUS "Columba: OMPL not found; plugins/ompl skipped (apt-get install libompl-dev)")
  return()
endif()

# OMPL_LIBRARIES also names the libraries OMPL was built against (Boost.Serialization, ODE) by
# their development files, which Debian's libompl-dev does not pull in; libompl.so records them
# itself, and this plugin calls none of them, so only libompl is linked.
list(FILTER OMPL_LIBRARIES INCLUDE REGEX "libompl")

columba_add_plugin(ompl
  SOURCES
    plugin.cpp
    planners.cpp
    ompl_solver.cpp
    planning.cpp
    meter.cpp
    session.cpp
    resample.cpp
  LIBRARIES ${OMPL_LIBRARIES})
# SYSTEM: OMPL's and Boost's headers are not held to our warnings.
target_include_directories(columba_plugin_ompl SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
# Never unloaded: OMPL keeps process-wide state that holds objects made here (SelfConfig's cache
# of every SpaceInformation a planner configured its range from, destroyed at exit), so unloading
# this plugin before exit would leave libompl calling into unmapped code.
target_link_options(columba_plugin_ompl PRIVATE -Wl,-z,nodelete)
