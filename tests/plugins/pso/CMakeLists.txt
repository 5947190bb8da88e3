columba_add_test(pso_test SOURCES pso_test.cpp
                 DEPENDS columba_plugin_pso columba_plugin_benchmarks)
