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
# Never unloaded (-z nodelete): Ceres and the libraries it brings (glog among them) keep static
# state that nothing frees. When the registry closed this plugin, they were unloaded with it and
# that memory abandoned: LeakSanitizer counted 7 712 bytes in 207 allocations on every command that
# opened the plugin (none with this flag). Kept mapped until exit, the memory stays reachable from
# their globals, as in a program linked with Ceres directly.
target_link_options(columba_plugin_ceres PRIVATE -Wl,-z,nodelete)
