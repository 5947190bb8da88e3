# The page of `columba view`: src/viewer.js and its modules with three.js bundled by esbuild into
# one script, beside the template and the style sheet, at <prefix>/share/columba/viewer in the
# build tree (at build time) and in an install; the columba binary inlines them into each page.
if(NOT COLUMBA_HAVE_VIEWER)
  return()
endif()

set(viewer_build_dir ${PROJECT_BINARY_DIR}/${COLUMBA_VIEWER_INSTALL_DIR})
set(viewer_bundle ${viewer_build_dir}/viewer.bundle.js)
file(GLOB viewer_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.js)
set(viewer_static ${CMAKE_CURRENT_SOURCE_DIR}/src/viewer.html ${CMAKE_CURRENT_SOURCE_DIR}/src/viewer.css)
set(viewer_static_copies ${viewer_build_dir}/viewer.html ${viewer_build_dir}/viewer.css)

# Minified, as one classic script (an IIFE, so it runs from file:// without module loading); the
# licence comments of three.js are kept at its end.
add_custom_command(OUTPUT ${viewer_bundle}
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/node_modules/.bin/esbuild
          ${CMAKE_CURRENT_SOURCE_DIR}/src/viewer.js --bundle --minify --format=iife
          --target=es2020 --legal-comments=eof --log-level=warning --outfile=${viewer_bundle}
  DEPENDS ${viewer_sources} ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
  COMMENT "Bundling the viewer page (three.js and apps/viewer/src) into ${viewer_bundle}")
add_custom_command(OUTPUT ${viewer_static_copies}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${viewer_build_dir}
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${viewer_static} ${viewer_build_dir}
  DEPENDS ${viewer_static}
  COMMENT "Copying the viewer page's template and style sheet to ${viewer_build_dir}")
add_custom_target(columba_viewer_page ALL DEPENDS ${viewer_bundle} ${viewer_static_copies})
install(FILES ${viewer_bundle} ${viewer_static} DESTINATION ${COLUMBA_VIEWER_INSTALL_DIR})
