#pragma once
// DIR/results.jsonl: one JSON record per finished run, one line each. A line is written with a
// single write() on a file opened for appending and fsync'ed before the next run starts, so a
// campaign killed at any moment leaves every finished run on disk and at most one torn last line
// (no newline, or not valid JSON), which the next reader detects.

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace columba::campaign {

struct ResultsScan {
  std::vector<nlohmann::json> records;
  std::uintmax_t good_bytes = 0;  // the length of the file up to the last good line
  std::string torn;               // what was wrong with the last line; empty when none
};

// Reads every line. A malformed last line is reported in `torn`, never parsed into a record; a
// malformed line before the last is a failure naming the file and line (that is corruption, not
// an interrupted write). Each record is checked (record_check.hpp): a malformed one is a usage
// error naming the file and line. A run found twice (two writers, a file appended twice) is kept
// once, at its first line, with a warning naming both lines. A missing file reads as empty.
ResultsScan scan_results(const std::filesystem::path& file);
// The same from a stream of such a file's content; `file` names it in messages.
ResultsScan scan_results(std::istream& in, const std::filesystem::path& file);

// Truncates the file to its good lines when the scan found a torn one, saying so on stderr.
void drop_torn_line(const std::filesystem::path& file, const ResultsScan& scan);

// For readers (table, plot): the records, with a warning on stderr about a torn last line (the
// file is left alone: a campaign may still be writing it). A missing or empty file is a usage
// error.
std::vector<nlohmann::json> read_results(const std::filesystem::path& file);

class ResultsWriter {
 public:
  explicit ResultsWriter(const std::filesystem::path& file);
  ~ResultsWriter();
  ResultsWriter(const ResultsWriter&) = delete;
  ResultsWriter& operator=(const ResultsWriter&) = delete;

  // Appends record.dump() and a newline, then fsyncs.
  void append(const nlohmann::json& record);

 private:
  std::filesystem::path file_;
  int fd_ = -1;
};

}  // namespace columba::campaign
