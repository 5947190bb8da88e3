#include "cli_support.hpp"

#include <charconv>
#include <cmath>
#include <iostream>
#include <limits>

#include "columba/campaign/results.hpp"
#include "columba/error.hpp"
#include "columba/json_text.hpp"
#include "columba/options.hpp"
#include "columba/thread_pool.hpp"

namespace columba::cli {

Registry open_registry() {
  Registry registry;
  for (const auto& failure : registry.failures_so_far())
    std::cerr << "columba: warning: skipped plugin " << failure.file.string() << ": "
              << failure.reason << '\n';
  return registry;
}

nlohmann::json read_json(const std::filesystem::path& path) {
  return parse_json(read_text(path), path.string());
}

void create_folder(const std::filesystem::path& folder) {
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error) throw Error("cannot create the folder '" + folder.string() + "': " + error.message());
}

CLI::Validator integer_at_least(std::int64_t min) {
  return CLI::Validator(
      [min](std::string& text) -> std::string {
        std::int64_t value = 0;
        const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (text.empty() || error != std::errc() || end != text.data() + text.size() || value < min)
          return "must be an integer >= " + std::to_string(min) + " (at most " +
                 std::to_string(std::numeric_limits<std::int64_t>::max()) + "), got '" + text + "'";
        return {};
      },
      "INT>=" + std::to_string(min));
}

namespace {

CLI::Validator real_check(bool (*accept)(double), std::string words) {
  return CLI::Validator(
      [accept, words](std::string& text) -> std::string {
        double value = 0.0;
        const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (text.empty() || error != std::errc() || end != text.data() + text.size() ||
            !accept(value))
          return "must be " + words + ", got '" + text + "'";
        return {};
      },
      "NUMBER");
}

}  // namespace

CLI::Validator positive_finite() {
  return real_check([](double v) { return std::isfinite(v) && v > 0.0; }, "a finite number > 0");
}

CLI::Validator finite() {
  return real_check([](double v) { return std::isfinite(v); }, "a finite number");
}

void ProblemArguments::add_to(CLI::App& command) {
  command.add_option("--problem", name, "Problem to solve (see `columba plugins`)")->required();
  command.add_option("--problem-opt", options, "Problem option KEY=VALUE (repeatable)")
      ->allow_extra_args(false);
}

std::shared_ptr<Problem> ProblemArguments::make(const Registry& registry) const {
  return registry.make_problem(name, option_json());
}

void add_input_file_argument(CLI::App& command, const std::string& name, std::string& file,
                             const std::string& description) {
  command.add_option(name, file, description)->required()->check(CLI::ExistingFile);
}

void add_results_argument(CLI::App& command, std::string& results) {
  add_input_file_argument(command, "results", results,
                          "DIR/results.jsonl written by `columba bench`");
}

std::vector<nlohmann::json> read_run_records(const std::filesystem::path& input) {
  if (std::filesystem::is_directory(input)) return campaign::read_results(input / "results.jsonl");
  if (input.extension() == ".jsonl") return campaign::read_results(input);
  return {read_json(input)};
}

CLI::Validator thread_count_check() {
  const std::string limit = std::to_string(ThreadPool::kMaxThreads);
  return CLI::Validator(
      [limit](std::string& text) -> std::string {
        std::size_t used = 0;
        long long value = -1;
        try {
          value = std::stoll(text, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used != text.size() || value < 0 || value > ThreadPool::kMaxThreads)
          return "'" + text + "' is not a thread count from 0 (every core) to " + limit +
                 " (the limit of a thread pool)";
        return {};
      },
      "0.." + limit, "THREAD_COUNT");
}

}  // namespace columba::cli
