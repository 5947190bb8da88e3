# A third-party problem plugin, built against an installed Columba alone:
#
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/path/to/columba/prefix
#   cmake --build build
#   COLUMBA_PLUGIN_PATH=$PWD/build columba run --problem pressure_vessel --solver aoqpio
cmake_minimum_required(VERSION 3.20)
project(columba_pressure_vessel VERSION 1.0.0 LANGUAGES CXX)

find_package(Columba 0.1 REQUIRED)

# Builds build/columba_pressure_vessel.so; `cmake --install` puts it in
# <prefix>/lib/columba/plugins (set COLUMBA_PLUGIN_INSTALL_DIR to change that).
columba_add_plugin(pressure_vessel SOURCES pressure_vessel.cpp)
