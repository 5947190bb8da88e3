# The campaign library and commands: statistics, campaign files, results files, tables, figures, and the
# `columba bench` and `columba report` CLI end to end (resume after SIGKILL, torn lines, refused
# changes, MPI; the results page).
columba_add_test(campaign_test
  SOURCES statistics_test.cpp spec_test.cpp results_test.cpp table_test.cpp schedule_test.cpp
          path_output_test.cpp campaign_cli_test.cpp findings_test.cpp report_cli_test.cpp
          plot_fleet_test.cpp
  LIBRARIES Columba::campaign columba_cli columba_uav_fleet_core GTest::gmock
  DEPENDS columba columba_plugin_pso columba_plugin_benchmarks columba_plugin_uav_fleet)

if(COLUMBA_HAVE_MPI)
  columba_add_test(campaign_mpi_test SOURCES campaign_mpi_test.cpp
                   DEPENDS columba columba_plugin_pso columba_plugin_benchmarks)
  target_compile_definitions(campaign_mpi_test PRIVATE COLUMBA_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
