columba_add_plugin(pso SOURCES pso.cpp)
