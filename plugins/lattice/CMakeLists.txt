columba_add_plugin(lattice SOURCES lattice.cpp station_grid.cpp search.cpp passages.cpp corridors.cpp)
