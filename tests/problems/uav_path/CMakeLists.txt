columba_add_test(uav_path_test
  SOURCES scenario_test.cpp terrain_test.cpp path_test.cpp cost_test.cpp gradient_test.cpp
          plugin_test.cpp
  LIBRARIES columba_uav_path_core
  DEPENDS columba_plugin_uav_path)
