# The `ipopt` refiner: IPOPT through its TNLP interface, one library, one component. IPOPT is
# found with pkg-config (the top-level CMakeLists.txt), as Debian ships no CMake package for it.
columba_add_plugin(ipopt
  SOURCES
    plugin.cpp
    ipopt_solver.cpp
    nlp.cpp
    difference_hessian.cpp
  LIBRARIES PkgConfig::IPOPT ${CMAKE_DL_LIBS})
