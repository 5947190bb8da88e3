#pragma once
// Where the test-only plugins are built: one folder per case under COLUMBA_TEST_PLUGINS_ROOT
// (tests/plugins of the build tree; tests/test_plugins/CMakeLists.txt lists the cases).

#include <filesystem>
#include <string>

namespace columba::test {

inline std::filesystem::path test_plugin_dir(const std::string& case_name) {
  return std::filesystem::path(COLUMBA_TEST_PLUGINS_ROOT) / case_name;
}

}  // namespace columba::test
