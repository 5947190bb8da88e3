# A third-party solver plugin, built against an installed Columba alone:
#
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/path/to/columba/prefix
#   cmake --build build
#   COLUMBA_PLUGIN_PATH=$PWD/build columba run --problem sphere --solver one_plus_one_es
cmake_minimum_required(VERSION 3.20)
project(columba_one_plus_one_es VERSION 1.0.0 LANGUAGES CXX)

find_package(Columba 0.1 REQUIRED)

columba_add_plugin(one_plus_one_es SOURCES one_plus_one_es.cpp)
