# The nlopt plugin through the registry, like any user; rosenbrock from the benchmarks plugin.
columba_add_test(nlopt_test SOURCES nlopt_test.cpp uav_test.cpp constrained_test.cpp
                 multistart_test.cpp
                 DEPENDS columba_plugin_nlopt columba_plugin_benchmarks columba_plugin_uav_path
                         columba_plugin_pso)
