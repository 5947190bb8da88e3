columba_add_plugin(constrained SOURCES
  plugin.cpp
  g01.cpp
  g04.cpp
  g06.cpp
  g07.cpp
  g09.cpp
  g10.cpp
  pressure_vessel.cpp
  welded_beam.cpp)
