# The pagmo:* solvers through the registry: convergence, budgets, determinism, faults, the
# constrained wrapping, the trace and option errors.
columba_add_test(pagmo_test SOURCES pagmo_test.cpp
                 DEPENDS columba_plugin_pagmo columba_plugin_benchmarks columba_plugin_constrained)
