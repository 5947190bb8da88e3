# The installed SDK: a relocatable CMake package (find_package(Columba) gives Columba::framework
# and columba_add_plugin()) and a pkg-config file, beside what the targets install themselves
# (headers, libcolumba and its libraries, the CLI, the bundled plugins).
#
#   <prefix>/lib/cmake/Columba/   ColumbaConfig.cmake, ColumbaConfigVersion.cmake,
#                                 ColumbaTargets*.cmake, ColumbaPlugin.cmake
#   <prefix>/lib/pkgconfig/columba.pc

include(CMakePackageConfigHelpers)

set(COLUMBA_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Columba)
set(COLUMBA_PKGCONFIG_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# The plugin ABI version, read from the one header that defines it, for the package's users.
file(STRINGS ${PROJECT_SOURCE_DIR}/framework/include/columba/abi.hpp columba_abi_line
     REGEX "^#define COLUMBA_ABI_VERSION [0-9]+$")
string(REGEX REPLACE "^#define COLUMBA_ABI_VERSION " "" COLUMBA_ABI_VERSION "${columba_abi_line}")
if(NOT COLUMBA_ABI_VERSION MATCHES "^[0-9]+$")
  message(FATAL_ERROR "ColumbaPackage: no '#define COLUMBA_ABI_VERSION N' line in "
                      "framework/include/columba/abi.hpp")
endif()

# The optimisation a plugin gets when its project sets no build type (ColumbaPlugin.cmake).
set(COLUMBA_RELEASE_FLAGS "${CMAKE_CXX_FLAGS_RELEASE}")

install(EXPORT ColumbaTargets
  NAMESPACE Columba::
  FILE ColumbaTargets.cmake
  DESTINATION ${COLUMBA_CMAKE_INSTALL_DIR})

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/ColumbaConfig.cmake.in
  ${PROJECT_BINARY_DIR}/cmake/ColumbaConfig.cmake
  INSTALL_DESTINATION ${COLUMBA_CMAKE_INSTALL_DIR}
  PATH_VARS CMAKE_INSTALL_INCLUDEDIR CMAKE_INSTALL_LIBDIR CMAKE_INSTALL_BINDIR
            COLUMBA_PLUGIN_INSTALL_DIR)
# While Columba is 0.x a minor release may change the API; the ABI version guards the binaries.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/ColumbaConfigVersion.cmake
  VERSION ${PROJECT_VERSION}
  COMPATIBILITY SameMinorVersion)
install(FILES
  ${PROJECT_BINARY_DIR}/cmake/ColumbaConfig.cmake
  ${PROJECT_BINARY_DIR}/cmake/ColumbaConfigVersion.cmake
  ${CMAKE_CURRENT_LIST_DIR}/ColumbaPlugin.cmake
  DESTINATION ${COLUMBA_CMAKE_INSTALL_DIR})

# pkg-config: the prefix is found from the .pc file's own folder, so `--prefix` at install time
# and moving the tree both work.
file(RELATIVE_PATH COLUMBA_PKGCONFIG_TO_PREFIX /prefix/${COLUMBA_PKGCONFIG_INSTALL_DIR} /prefix)
string(REGEX REPLACE "/$" "" COLUMBA_PKGCONFIG_TO_PREFIX "${COLUMBA_PKGCONFIG_TO_PREFIX}")
configure_file(${PROJECT_SOURCE_DIR}/columba.pc.in ${PROJECT_BINARY_DIR}/columba.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/columba.pc DESTINATION ${COLUMBA_PKGCONFIG_INSTALL_DIR})
