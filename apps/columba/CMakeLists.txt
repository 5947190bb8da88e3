find_package(CLI11 REQUIRED)
add_executable(columba main.cpp)
target_link_libraries(columba PRIVATE Columba::framework CLI11::CLI11)
install(TARGETS columba RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
