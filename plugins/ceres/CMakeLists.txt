# The `ceres:` refiners. Ceres' headers are expensive to compile, so only least_squares.cpp and
# line_search.cpp include its solver headers; the rest sees ceres/types.h at most.
find_package(Ceres REQUIRED)

columba_add_plugin(ceres
  SOURCES
    plugin.cpp
    settings.cpp
    ceres_solver.cpp
    monitor.cpp
    least_squares.cpp
    line_search.cpp
  LIBRARIES Ceres::ceres)
