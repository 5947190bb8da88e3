#pragma once
// Running the built `columba` binary from the CLI tests: a command line with an optional
// COLUMBA_PLUGIN_PATH, shell quoting, and small readers for its outputs.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "test_plugin_dirs.hpp"
#include "test_support.hpp"

namespace columba::test {

// Single-quotes a word for /bin/sh.
inline std::string shell_quoted(const std::string& word) {
  std::string out = "'";
  for (const char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// `columba ARGUMENTS` (already quoted as needed), with COLUMBA_PLUGIN_PATH set to the given
// test-plugin folders, or empty (the bundled plugins only).
inline CommandResult columba(const std::string& arguments,
                             const std::vector<std::string>& plugin_cases = {}) {
  std::string path;
  for (const auto& name : plugin_cases)
    path += (path.empty() ? "" : ":") + test_plugin_dir(name).string();
  return run_command("COLUMBA_PLUGIN_PATH=" + shell_quoted(path) + " " + shell_quoted(cli()) + " " +
                     arguments);
}

// The lines of a text.
inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The first line that starts with `word` followed by a space (a table row), or "".
inline std::string row_of(const std::string& table, const std::string& word) {
  for (const auto& line : lines_of(table))
    if (line.rfind(word + " ", 0) == 0) return line;
  return {};
}

// True when the program died of a signal (the shell reports 128 + signal number).
inline bool crashed(const CommandResult& r) { return r.exit_code < 0 || r.exit_code > 128; }

// Expects a usage failure: exit code 2, and each fragment in stderr.
inline void expect_usage_error(const CommandResult& r, const std::vector<std::string>& fragments) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  for (const auto& fragment : fragments) EXPECT_THAT(r.err, ::testing::HasSubstr(fragment));
}

}  // namespace columba::test
