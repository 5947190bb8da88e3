# Flight plans from a problem's report — geodesy through PROJ, the writers and readers of
# QGroundControl .plan, MAVLink QGC WPL 110, KML, GeoJSON and GPX (the last three read through
# GDAL's OGR drivers).
#
#   columba_mission_options  what the command line names (formats, altitude references, checks)
#   columba_mission          libcolumba_mission.so beside libcolumba: the rest, with PROJ and
#                            GDAL; the CLI opens it on first use (library.hpp), the tests link it
find_package(GDAL REQUIRED)
find_package(PROJ REQUIRED CONFIG)

add_library(columba_mission_options STATIC options.cpp)
target_include_directories(columba_mission_options PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(columba_mission_options PUBLIC Columba::framework)
set_target_properties(columba_mission_options PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(columba_mission SHARED
  geodesy.cpp
  mission.cpp
  formats.cpp
  plan.cpp
  wpl.cpp
  kml.cpp
  geojson.cpp
  gpx.cpp
  ogr_reader.cpp
  import.cpp
  library.cpp)
target_link_libraries(columba_mission PUBLIC columba_mission_options Columba::framework
                      Columba::campaign PRIVATE GDAL::GDAL PROJ::proj)
install(TARGETS columba_mission LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
