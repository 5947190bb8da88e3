# The `columba` CLI end to end, through the built binary: plugins, run, evaluate, help, and every
# bad input with its exit code and message. Test plugins come in through COLUMBA_PLUGIN_PATH.
columba_add_test(cli_test
  SOURCES
    cli_plugins_test.cpp
    cli_run_test.cpp
    cli_errors_test.cpp
    cli_evaluate_test.cpp
  LIBRARIES GTest::gmock
  DEPENDS columba columba_plugin_pso columba_plugin_benchmarks columba_test_plugins)
# The path round trip of cli_evaluate_test.cpp runs on uav_path where it is built.
if(TARGET columba_plugin_uav_path)
  add_dependencies(cli_test columba_plugin_uav_path)
endif()

# Which libraries a command loads (GDAL and PROJ only when it needs them), on uav_path scenarios.
if(TARGET columba_plugin_uav_path AND TARGET columba_mission_io)
  columba_add_test(cli_start_up_test
    SOURCES cli_start_up_test.cpp
    LIBRARIES GTest::gmock
    DEPENDS columba columba_plugin_uav_path columba_plugin_pso columba_mission_io)
endif()

# The bad-input suite: a table of bad inputs across every command and file the CLI reads. Cases on
# uav_path, uav_fleet, pio, nlopt, pagmo, lattice or ompl are skipped when that plugin is not built.
set(bad_input_plugins columba columba_plugin_pso columba_plugin_benchmarks columba_test_plugins)
foreach(plugin pio uav_path uav_fleet nlopt pagmo lattice ompl)
  if(TARGET columba_plugin_${plugin})
    list(APPEND bad_input_plugins columba_plugin_${plugin})
  endif()
endforeach()
if(TARGET columba_mission_io)
  list(APPEND bad_input_plugins columba_mission_io)
endif()
columba_add_test(cli_bad_input_test
  SOURCES cli_bad_input_test.cpp
  LIBRARIES GTest::gmock
  DEPENDS ${bad_input_plugins})

# The time budget as a property of every solver family with an extreme setting (families whose
# plugin is not built are skipped).
set(budget_plugins columba columba_plugin_pso)
foreach(plugin pio uav_path nlopt ceres lattice ompl pagmo constrained)
  if(TARGET columba_plugin_${plugin})
    list(APPEND budget_plugins columba_plugin_${plugin})
  endif()
endforeach()
columba_add_test(cli_budget_test
  SOURCES cli_budget_test.cpp
  LIBRARIES GTest::gmock
  DEPENDS ${budget_plugins})
