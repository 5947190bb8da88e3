# columba_mission: flight plans from a problem's report — geodesy through PROJ, the writers and
# readers of QGroundControl .plan, MAVLink QGC WPL 110, KML, GeoJSON and GPX (the last three
# read through GDAL's OGR drivers). A library so the tests reach each part.
find_package(GDAL REQUIRED)
find_package(PROJ REQUIRED CONFIG)

add_library(columba_mission STATIC
  geodesy.cpp
  mission.cpp
  formats.cpp
  plan.cpp
  wpl.cpp
  kml.cpp
  geojson.cpp
  gpx.cpp
  ogr_reader.cpp
  import.cpp)
target_include_directories(columba_mission PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(columba_mission PUBLIC Columba::framework Columba::campaign
                      PRIVATE GDAL::GDAL PROJ::proj)
