# Flight plans from a problem's report, in columba::mission (include/columba/mission/): geodesy
# through PROJ, the writers and readers of QGroundControl .plan, MAVLink QGC WPL 110, KML, GeoJSON
# and GPX (the last three read through GDAL's OGR drivers). GDAL and PROJ are loaded on first use
# (columba/internal/sibling_library.hpp):
#
#   columba_mission     libcolumba_mission.so: what the command line names (formats, altitude
#                       references, vehicle and firmware types, the export options' checks) and
#                       the front (loader.hpp, src/loader.cpp), which opens libcolumba_mission_io
#                       on the first write or read; always built, so that a build without GDAL
#                       says so when a mission is asked for
#   columba_mission_io  libcolumba_mission_io.so beside it: the rest, with PROJ and GDAL
#                       (src/io.hpp, src/io.cpp); built with COLUMBA_WITH_GDAL, linked by the tests
add_library(columba_mission SHARED src/options.cpp src/loader.cpp src/fleet.cpp)
add_library(Columba::mission ALIAS columba_mission)
target_include_directories(columba_mission PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(columba_mission PUBLIC Columba::framework
                      PRIVATE $<BUILD_INTERFACE:columba_internal>)
set_target_properties(columba_mission PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  EXPORT_NAME mission)
set(mission_targets columba_mission)

if(COLUMBA_HAVE_GDAL)
  find_package(GDAL REQUIRED)
  find_package(PROJ REQUIRED CONFIG)
  add_library(columba_mission_io SHARED
    src/geodesy.cpp
    src/mission.cpp
    src/formats.cpp
    src/plan.cpp
    src/wpl.cpp
    src/kml.cpp
    src/geojson.cpp
    src/gpx.cpp
    src/mission_reader.cpp
    src/xml_numbers.cpp
    src/ogr_reader.cpp
    src/import.cpp
    src/io.cpp)
  add_library(Columba::mission_io ALIAS columba_mission_io)
  target_link_libraries(columba_mission_io PUBLIC columba_mission
    PRIVATE Columba::campaign $<BUILD_INTERFACE:columba_internal> GDAL::GDAL PROJ::proj)
  # Unversioned, as libcolumba_raster_io: the front opens it by this one file name.
  set_target_properties(columba_mission_io PROPERTIES EXPORT_NAME mission_io)
  target_compile_definitions(columba_mission PRIVATE COLUMBA_MISSION_IO_BUILT)
  list(APPEND mission_targets columba_mission_io)
else()
  message(STATUS "Columba: the mission writers and readers are skipped (COLUMBA_WITH_GDAL is off "
                 "or GDAL was not found); the commands that need them say so")
endif()

install(TARGETS ${mission_targets} EXPORT ColumbaTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/columba/mission DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/columba)
