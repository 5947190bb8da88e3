#pragma once
// What several subcommands share: the registry (with its load failures reported), files read and
// written with errors that name them, and the --problem / --problem-opt pair.

#include <CLI/CLI.hpp>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "columba/internal/text_file.hpp"
#include "columba/registry.hpp"

namespace columba::cli {

// The registry over the default search path; every plugin file that failed to load while it was
// scanned (the files without a current index entry) is reported on stderr as a warning (the
// other plugins stay usable). `columba plugins` opens and reports every file.
Registry open_registry();

// Files are read and written with columba/internal/text_file.hpp (read_text, write_text,
// reason_of). Parses a JSON file strictly (columba/json_text.hpp); a failure names the file, line
// and column.
nlohmann::json read_json(const std::filesystem::path& path);

// Creates the folder and its parents; an Error naming it and the reason when it cannot (a file
// in the way, no permission).
void create_folder(const std::filesystem::path& folder);

// Checks for numeric flags, in words ("--budget-evals: must be an integer >= 1, got '0'"). CLI11's
// own PositiveNumber prints its range with 309 digits, lets NaN through (a NaN time budget never
// stops a run) and saturates integers beyond 64 bits.
CLI::Validator integer_at_least(std::int64_t min);  // an integer in [min, 2^63 - 1]
CLI::Validator positive_finite();                   // a finite number > 0
CLI::Validator finite();                            // a finite number

struct ProblemArguments {
  std::string name;
  std::vector<std::string> options;  // KEY=VALUE

  void add_to(CLI::App& command);
  nlohmann::json option_json() const { return parse_key_values(options, "--problem-opt"); }
  std::shared_ptr<Problem> make(const Registry& registry) const;
};

// A required positional argument naming a file that must exist.
void add_input_file_argument(CLI::App& command, const std::string& name, std::string& file,
                             const std::string& description);
// The one of the commands that read a campaign's results (table, plot, report): DIR/results.jsonl.
void add_results_argument(CLI::App& command, std::string& results);
// The run records of a result: a campaign's folder or .jsonl, every record; anything else, the
// one record of a run (`run --json`).
std::vector<nlohmann::json> read_run_records(const std::filesystem::path& input);

// The check of a thread-count option: 0 (every core) up to ThreadPool::kMaxThreads; beyond it a
// usage error naming the option and the limit.
CLI::Validator thread_count_check();

}  // namespace columba::cli
