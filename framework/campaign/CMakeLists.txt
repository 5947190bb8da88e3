# libcolumba_campaign: campaigns for any front end (the columba CLI is one): the campaign file,
# the runner, the results file, progress, statistics and tables, and the MPI cluster.
add_library(columba_campaign SHARED
  src/cluster.cpp
  src/diff.cpp
  src/findings.cpp
  src/folder_lock.cpp
  src/ompl_log.cpp
  src/parallel_runs.cpp
  src/progress.cpp
  src/provenance.cpp
  src/record_check.cpp
  src/results.cpp
  src/runner.cpp
  src/schedule.cpp
  src/spec.cpp
  src/statistics.cpp
  src/table.cpp
  src/text_table.cpp)
add_library(Columba::campaign ALIAS columba_campaign)
target_include_directories(columba_campaign PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(columba_campaign PUBLIC Columba::framework)
set_target_properties(columba_campaign PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  EXPORT_NAME campaign)

# Optional MPI, to spread a campaign over the ranks of an MPI job (src/cluster.cpp): on when
# COLUMBA_WITH_MPI is on and an MPI was found (the top-level CMakeLists.txt looks for it).
if(COLUMBA_HAVE_MPI)
  target_link_libraries(columba_campaign PRIVATE MPI::MPI_CXX)
  target_compile_definitions(columba_campaign PRIVATE COLUMBA_WITH_MPI)
endif()
message(STATUS "Columba: MPI for campaigns ${COLUMBA_HAVE_MPI}")

install(TARGETS columba_campaign EXPORT ColumbaTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/columba/campaign DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/columba)
