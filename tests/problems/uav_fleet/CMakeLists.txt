columba_add_test(uav_fleet_test
  SOURCES scenario_test.cpp identity_test.cpp derivatives_test.cpp separation_test.cpp
          planner_test.cpp screen_test.cpp
  LIBRARIES columba_uav_fleet_core
  DEPENDS columba_plugin_uav_fleet columba_plugin_lattice columba_plugin_nlopt)
