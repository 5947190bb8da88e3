# libFuzzer targets for every reader of user input (COLUMBA_FUZZ=ON, clang, in the sanitizer build
# that ./make.sh sanitize and ./make.sh fuzz share). Each is a program in tests/fuzz/bin; its seed
# corpus is corpus/<name without fuzz_>/ beside this file. ./make.sh fuzz N runs each on N inputs;
# docs/testing.md says how to run them for longer.
#
# libFuzzer is guided by the coverage of the code it runs: the targets are built with
# -fsanitize=fuzzer, and the library sources that read input with -fsanitize=fuzzer-no-link
# (coverage without libFuzzer's main), only those, so that the rest of the sanitizer build (the
# cost kernels the suite exercises) is not slowed by the comparison hooks.
set(fuzz_bin ${PROJECT_BINARY_DIR}/tests/fuzz/bin)

# columba_fuzz_coverage(TARGET FOLDER source...): the sources, in FOLDER of the source tree.
function(columba_fuzz_coverage target folder)
  list(TRANSFORM ARGN PREPEND ${PROJECT_SOURCE_DIR}/${folder}/ OUTPUT_VARIABLE sources)
  set_source_files_properties(${sources} TARGET_DIRECTORY ${target} PROPERTIES
    COMPILE_OPTIONS -fsanitize=fuzzer-no-link)
endfunction()
columba_fuzz_coverage(columba_framework framework src/json_text.cpp src/json_reader.cpp
                      src/pipeline_spec.cpp src/budget.cpp)
columba_fuzz_coverage(columba_campaign framework/campaign src/spec.cpp src/results.cpp
                      src/record_check.cpp)
columba_fuzz_coverage(columba_cli apps/columba decision_vector.cpp path_output.cpp)

add_custom_target(columba_fuzz_targets)

# columba_fuzz_target(NAME [SOURCE file] [DEFINITIONS def...] LIBRARIES lib...): fuzz_NAME from
# fuzz_NAME.cpp, or from SOURCE built with DEFINITIONS (one source serving several targets).
function(columba_fuzz_target name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "SOURCE" "DEFINITIONS;LIBRARIES")
  set(target fuzz_${name})
  if(NOT arg_SOURCE)
    set(arg_SOURCE ${target}.cpp)
  endif()
  add_executable(${target} ${arg_SOURCE})
  target_compile_definitions(${target} PRIVATE ${arg_DEFINITIONS})
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${target} PRIVATE ${arg_LIBRARIES})
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${fuzz_bin})
  add_dependencies(columba_fuzz_targets ${target})
endfunction()

columba_fuzz_target(campaign LIBRARIES Columba::campaign)
columba_fuzz_target(pipeline LIBRARIES Columba::framework)
columba_fuzz_target(results LIBRARIES Columba::campaign)
if(COLUMBA_HAVE_GDAL)
  columba_fuzz_coverage(columba_uav_path_core problems/uav_path scenario.cpp uav_problem.cpp)
  columba_fuzz_target(scenario LIBRARIES columba_uav_path_core)
  columba_fuzz_target(evaluate_x LIBRARIES columba_uav_path_core columba_cli)
  columba_fuzz_target(evaluate_waypoints LIBRARIES columba_uav_path_core columba_cli)
  # The mission readers, one target per format, and the raster reader on ESRI ASCII grids.
  columba_fuzz_coverage(columba_mission_io framework/mission src/plan.cpp src/wpl.cpp
                        src/xml_numbers.cpp src/geojson.cpp src/ogr_reader.cpp
                        src/mission_reader.cpp src/formats.cpp)
  columba_fuzz_coverage(columba_raster_io framework/raster src/read_elevation_grid.cpp)
  foreach(format_value plan:kPlan wpl:kWpl kml:kKml geojson:kGeoJson gpx:kGpx)
    string(REPLACE ":" ";" format_value ${format_value})
    list(GET format_value 0 format)
    list(GET format_value 1 value)
    columba_fuzz_target(mission_${format} SOURCE fuzz_mission.cpp
                        DEFINITIONS COLUMBA_FUZZ_FORMAT=${value} LIBRARIES columba_mission_io)
  endforeach()
  columba_fuzz_target(raster_header LIBRARIES columba_raster GDAL::GDAL)
endif()
