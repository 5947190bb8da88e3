find_package(GDAL REQUIRED)
columba_add_test(spso_uav_test
  SOURCES spso_cost_test.cpp spso_reference_test.cpp spso_problem_test.cpp spso_cli_test.cpp
          spso_constraints_test.cpp spso_path_form_test.cpp
          spso_test_terrain.cpp
  LIBRARIES GDAL::GDAL
  DEPENDS columba_plugin_spso_uav columba)
target_compile_definitions(spso_uav_test PRIVATE
  SPSO_OCTAVE_REFERENCE="${CMAKE_CURRENT_SOURCE_DIR}/octave_reference.txt"
  SPSO_OCTAVE_SPHERICAL_REFERENCE="${CMAKE_CURRENT_SOURCE_DIR}/octave_spherical_reference.txt")
