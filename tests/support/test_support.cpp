#include "test_support.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "test_plugin_dirs.hpp"

namespace columba::test {

const Registry& bundled_registry() {
  static const Registry registry({plugin_dir()});
  return registry;
}

const Registry& registry_with_probes() {
  static const Registry registry({plugin_dir(), test_plugin_dir("probes")});
  return registry;
}

CommandResult run_command(const std::string& command_line) {
  static int counter = 0;
  const auto err_path =
      std::filesystem::temp_directory_path() /
      ("columba_test_stderr_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  const std::string full = command_line + " 2>" + err_path.string();
  FILE* pipe = ::popen(full.c_str(), "r");
  if (pipe == nullptr) throw std::runtime_error("popen failed: " + command_line);
  CommandResult result;
  char buffer[4096];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) result.out.append(buffer, n);
  const int status = ::pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.err = read_file(err_path);
  std::filesystem::remove(err_path);
  return result;
}

TempDir::TempDir(const std::string& name)
    : path_(binary_dir() / "tests" / "tmp" / (name + "_" + std::to_string(::getpid()))) {
  std::filesystem::remove_all(path_);
  std::filesystem::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::map<std::string, nlohmann::json> records_without_times(const std::filesystem::path& results) {
  std::map<std::string, nlohmann::json> records;
  std::istringstream text(read_file(results));
  for (std::string line; std::getline(text, line);) {
    auto r = nlohmann::json::parse(line);
    r.erase("seconds");
    r.erase("threads");
    for (auto& stage : r["stages"]) stage.erase("seconds");
    const auto id = r["problem_label"].get<std::string>() + "/" +
                    r["pipeline_label"].get<std::string>() + "/" +
                    std::to_string(r["run"].get<int>());
    EXPECT_TRUE(records.emplace(id, r).second) << "duplicated run " << id;
  }
  return records;
}

}  // namespace columba::test
