#include "cli_support.hpp"

#include <fstream>
#include <iostream>
#include <sstream>

#include "columba/error.hpp"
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

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw usage_error("cannot read file '" + path.string() + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

nlohmann::json read_json(const std::filesystem::path& path) {
  const std::string text = read_text(path);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    const std::size_t offset = std::min(e.byte == 0 ? 0 : e.byte - 1, text.size());
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i < offset; ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    throw usage_error(path.string() + ":" + std::to_string(line) + ":" + std::to_string(column) +
                      ": JSON syntax error: " + e.what());
  }
}

void write_text(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path temporary = path.string() + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary);
    if (!out) throw Error("cannot write file '" + path.string() + "'");
    out << text;
    if (!out.flush()) throw Error("error while writing file '" + path.string() + "'");
  }
  std::filesystem::rename(temporary, path);
}

void ProblemArguments::add_to(CLI::App& command) {
  command.add_option("--problem", name, "Problem to solve (see `columba plugins`)")->required();
  command.add_option("--problem-opt", options, "Problem option KEY=VALUE (repeatable)")
      ->allow_extra_args(false);
}

std::shared_ptr<Problem> ProblemArguments::make(const Registry& registry) const {
  return registry.make_problem(name, option_json());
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
