#pragma once
// Helpers shared by the test suites: where the built plugins and the CLI are, and running a
// command to check its output and exit code.

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "columba/registry.hpp"

namespace columba::test {

inline std::filesystem::path plugin_dir() { return COLUMBA_TEST_PLUGIN_DIR; }
inline std::filesystem::path source_dir() { return COLUMBA_TEST_SOURCE_DIR; }
inline std::filesystem::path binary_dir() { return COLUMBA_TEST_BINARY_DIR; }
inline std::string cli() { return COLUMBA_CLI; }

// The few tests that plan against the clock scale their wall-time budgets by this: the sanitizer
// build (./make.sh sanitize: -O1, ASan and UBSan) runs several times slower than Release.
#ifdef COLUMBA_TEST_SANITIZED
inline constexpr double kWallTimeScale = 4;
#else
inline constexpr double kWallTimeScale = 1;
#endif

// A registry over the bundled plugins only (not COLUMBA_PLUGIN_PATH), shared by a test program.
const Registry& bundled_registry();
// The bundled plugins and the test-only probes (random_search, far_corner; test_plugin_dirs.hpp),
// shared by a test program whose target depends on columba_test_plugins.
const Registry& registry_with_probes();

struct CommandResult {
  int exit_code = 0;
  std::string out;  // stdout
  std::string err;  // stderr
};

// Runs a shell command line, capturing stdout and stderr separately.
CommandResult run_command(const std::string& command_line);

// A fresh empty directory under the build tree's tests/tmp, removed when the object dies.
class TempDir {
 public:
  explicit TempDir(const std::string& name);
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

std::string read_file(const std::filesystem::path& path);
void write_file(const std::filesystem::path& path, const std::string& text);

// The records of a results.jsonl by run ("problem/pipeline/run"), without what depends on the
// schedule (wall times and the pool size), for comparing campaigns run differently; a run found
// twice fails the test.
std::map<std::string, nlohmann::json> records_without_times(const std::filesystem::path& results);

}  // namespace columba::test
