# spso_uav: the SPSO UAV benchmark (duongpm/SPSO) as a problem plugin, with its terrain.
columba_add_plugin(spso_uav
  SOURCES spso_uav.cpp spso_cost.cpp spso_constraints.cpp spso_encoding.cpp spso_terrain.cpp
          spso_path_form.cpp
  LIBRARIES columba_raster Boost::filesystem)

# The terrain goes to <prefix>/share/columba/spso in the build tree (at build time) and in an
# install; the plugin finds it relative to its own file, which sits at the same relative place.
set(spso_data_dir ${CMAKE_INSTALL_DATADIR}/columba/spso)
file(RELATIVE_PATH spso_data_from_plugin /${COLUMBA_PLUGIN_INSTALL_DIR} /${spso_data_dir})
target_compile_definitions(columba_plugin_spso_uav PRIVATE
  COLUMBA_SPSO_DATA_FROM_PLUGIN="${spso_data_from_plugin}")

set(spso_data_names ChrismasTerrain.tif LICENSE.txt README.md)
set(spso_build_data_dir ${PROJECT_BINARY_DIR}/${spso_data_dir})
list(TRANSFORM spso_data_names PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/data/ OUTPUT_VARIABLE spso_data_files)
list(TRANSFORM spso_data_names PREPEND ${spso_build_data_dir}/ OUTPUT_VARIABLE spso_build_data_files)
add_custom_command(OUTPUT ${spso_build_data_files}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${spso_build_data_dir}
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${spso_data_files} ${spso_build_data_dir}
  DEPENDS ${spso_data_files}
  COMMENT "Copying the SPSO terrain to ${spso_build_data_dir}")
add_custom_target(columba_spso_uav_data DEPENDS ${spso_build_data_files})
add_dependencies(columba_plugin_spso_uav columba_spso_uav_data)
install(FILES ${spso_data_files} DESTINATION ${spso_data_dir})
