# The page of `columba view` in a real browser: Debian's chromium, headless with software GL,
# driven by page_probe.mjs (Node.js, the DevTools protocol). The cases that open a page skip
# themselves when chromium is not installed; ./make.sh installs it.
columba_add_test(viewer_test
  SOURCES viewer_test.cpp
  LIBRARIES GTest::gmock columba_cli
  DEPENDS columba columba_plugin_pso columba_plugin_uav_path columba_plugin_uav_fleet
          columba_viewer_page)
target_include_directories(viewer_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/cli)
target_compile_definitions(viewer_test PRIVATE
  COLUMBA_NODE="${COLUMBA_NODE}"
  COLUMBA_PAGE_PROBE="${CMAKE_CURRENT_SOURCE_DIR}/page_probe.mjs")

# The page's data (no browser): what a fleet's page is given.
columba_add_test(viewer_page_data_test
  SOURCES page_data_test.cpp
  LIBRARIES columba_cli)
