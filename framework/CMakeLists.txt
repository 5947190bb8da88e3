set(commit_cpp ${CMAKE_CURRENT_BINARY_DIR}/generated/commit.cpp)
add_custom_target(columba_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${commit_cpp}
          -P ${PROJECT_SOURCE_DIR}/cmake/GitCommit.cmake
  BYPRODUCTS ${commit_cpp}
  COMMENT "Recording the git commit")

add_library(columba_framework SHARED
  src/batch_form.cpp
  src/budget.cpp
  src/context.cpp
  src/eigen_abi.cpp
  src/error.cpp
  src/evaluator.cpp
  src/gradient_check.cpp
  src/hessian_structure.cpp
  src/json_reader.cpp
  src/json_text.cpp
  src/memory.cpp
  src/feasibility.cpp
  src/finite_difference.cpp
  src/options.cpp
  src/options_summary.cpp
  src/path.cpp
  src/pipeline_run.cpp
  src/pipeline_spec.cpp
  src/plugin.cpp
  src/plugin_file.cpp
  src/plugin_index.cpp
  src/problem.cpp
  src/random.cpp
  src/record.cpp
  src/registry.cpp
  src/result.cpp
  src/run.cpp
  src/sibling_library.cpp
  src/solver.cpp
  src/text_file.cpp
  src/thread_pool.cpp
  src/version.cpp
  ${commit_cpp})
add_dependencies(columba_framework columba_commit)
# The random engine's block conversions and Box-Muller vectorise only when selects may become
# vector blends; values are unchanged: nothing reads floating-point exception flags.
set_source_files_properties(src/random.cpp PROPERTIES COMPILE_OPTIONS "-fno-trapping-math;-ffp-contract=off")
add_library(Columba::framework ALIAS columba_framework)
target_include_directories(columba_framework PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

# The plumbing the framework, its libraries and the CLI share but the SDK does not offer
# (internal/include/columba/internal/: whole text files, libraries opened on first use). Not
# installed; link it as $<BUILD_INTERFACE:columba_internal> from a target that is exported.
add_library(columba_internal INTERFACE)
target_include_directories(columba_internal INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/internal/include>)
target_link_libraries(columba_framework PRIVATE $<BUILD_INTERFACE:columba_internal>)
target_compile_features(columba_framework PUBLIC cxx_std_20)
target_link_libraries(columba_framework
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json Boost::headers
  PRIVATE Boost::filesystem Threads::Threads ${CMAKE_DL_LIBS})
target_compile_definitions(columba_framework PRIVATE
  COLUMBA_VERSION_STRING="${PROJECT_VERSION}"
  COLUMBA_INSTALL_PLUGIN_DIR="${CMAKE_INSTALL_PREFIX}/${COLUMBA_PLUGIN_INSTALL_DIR}")
set_target_properties(columba_framework PROPERTIES
  OUTPUT_NAME columba
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  EXPORT_NAME framework)

install(TARGETS columba_framework EXPORT ColumbaTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/columba DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
