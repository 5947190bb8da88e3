# The framework's own contracts, tested through its public headers: registry (with the test-only
# plugins of tests/test_plugins), options, budgets, random engine, thread pool, evaluator,
# context, finite differences, pipelines, run records and the memory check.
columba_add_test(framework_test
  SOURCES
    registry_test.cpp
    registry_index_test.cpp
    options_test.cpp
    budget_test.cpp
    random_test.cpp
    vector_math_test.cpp
    finite_difference_test.cpp
    thread_pool_test.cpp
    evaluator_test.cpp
    cost_timing_test.cpp
    constrained_evaluator_test.cpp
    sparse_jacobian_test.cpp
    context_test.cpp
    pipeline_spec_test.cpp
    pipeline_run_test.cpp
    record_test.cpp
    json_text_test.cpp
    json_reader_test.cpp
    memory_test.cpp
  LIBRARIES GTest::gmock
  DEPENDS columba_plugin_pso columba_plugin_benchmarks columba_test_plugins)
# context_test.cpp drives the probe solvers in process (tests/test_plugins/probe_solvers.hpp).
target_include_directories(framework_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/test_plugins)
