# Missions (framework/mission): geodesy checked against PROJ's command-line cs2cs, every
# format's round trip, GDAL's ogrinfo reading what we write, and the CLI end to end. The tools
# are found here, at configure time (Debian: proj-bin, gdal-bin); a test that needs a missing
# one is skipped and says so.
find_program(COLUMBA_CS2CS cs2cs)
find_program(COLUMBA_OGRINFO ogrinfo)
foreach(tool COLUMBA_CS2CS COLUMBA_OGRINFO)
  if(NOT ${tool})
    message(STATUS "Columba: ${tool} not found; the mission tests that need it are skipped")
    set(${tool} "")
  endif()
endforeach()

columba_add_test(mission_test
  SOURCES choices_test.cpp geodesy_test.cpp formats_test.cpp import_test.cpp reader_test.cpp
          cli_mission_test.cpp fleet_test.cpp
  LIBRARIES columba_mission_io columba_uav_path_core columba_uav_fleet_core GTest::gmock
  DEPENDS columba columba_plugin_uav_path columba_plugin_uav_fleet columba_plugin_pso)
target_compile_definitions(mission_test PRIVATE
  COLUMBA_CS2CS="${COLUMBA_CS2CS}" COLUMBA_OGRINFO="${COLUMBA_OGRINFO}")
