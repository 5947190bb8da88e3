#pragma once
// What several subcommands share: the registry (with its load failures reported), files read and
// written with errors that name them, and the --problem / --problem-opt pair.

#include <CLI/CLI.hpp>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "columba/registry.hpp"

namespace columba::cli {

// The registry over the default search path; every plugin file that failed to load while it was
// scanned (the files without a current index entry) is reported on stderr as a warning (the
// other plugins stay usable). `columba plugins` opens and reports every file.
Registry open_registry();

std::string read_text(const std::filesystem::path& path);
// Parses a JSON file; a syntax error names the file, line and column.
nlohmann::json read_json(const std::filesystem::path& path);
// Writes text atomically enough for results: to path.tmp, then renamed over path.
void write_text(const std::filesystem::path& path, const std::string& text);

struct ProblemArguments {
  std::string name;
  std::vector<std::string> options;  // KEY=VALUE

  void add_to(CLI::App& command);
  nlohmann::json option_json() const { return parse_key_values(options, "--problem-opt"); }
  std::shared_ptr<Problem> make(const Registry& registry) const;
};

// The check of a thread-count option: 0 (every core) up to ThreadPool::kMaxThreads; beyond it a
// usage error naming the option and the limit.
CLI::Validator thread_count_check();

}  // namespace columba::cli
