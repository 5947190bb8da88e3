find_package(CLI11 REQUIRED)

# The commands live in a library so that tests can reach their parts (tables, statistics).
add_library(columba_cli STATIC
  cli_support.cpp
  cmd_evaluate.cpp
  cmd_plugins.cpp
  cmd_run.cpp
  path_output.cpp
  text_table.cpp)
target_include_directories(columba_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(columba_cli PUBLIC Columba::framework CLI11::CLI11)

add_executable(columba main.cpp)
target_link_libraries(columba PRIVATE columba_cli)
install(TARGETS columba RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
