#include "columba/campaign/results.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>

#include "columba/campaign/record_check.hpp"
#include "columba/campaign/runner.hpp"
#include "columba/error.hpp"
#include "columba/json_text.hpp"

namespace columba::campaign {

namespace {

// A line as a record, or "" when it is one; else what is wrong with it.
std::string parse_record(const std::string& line, nlohmann::json& record) {
  JsonTextFailure failure;
  auto parsed = try_parse_json(line, failure);
  if (!parsed) return "column " + std::to_string(failure.column) + ": " + failure.reason;
  if (!parsed->is_object()) return std::string("a JSON ") + parsed->type_name() + ", not a record";
  record = std::move(*parsed);
  return {};
}

// Keeps the first record of each run; a later one (two writers, or a file concatenated twice)
// is left out with a warning naming both lines, so no run is counted twice.
class DuplicateFilter {
 public:
  explicit DuplicateFilter(const std::filesystem::path& file) : file_(file) {}
  ~DuplicateFilter() {
    if (duplicates_ > kShown)
      std::cerr << "columba: warning: " << file_.string() << ": " << duplicates_
                << " duplicate runs in all, each ignored after its first line\n";
  }
  DuplicateFilter(const DuplicateFilter&) = delete;
  DuplicateFilter& operator=(const DuplicateFilter&) = delete;

  bool first(const nlohmann::json& record, std::size_t line) {
    if (!record.contains("problem_label") || !record.contains("pipeline_label") ||
        !record.contains("run"))
      return true;
    const std::string where = file_.string() + ":" + std::to_string(line);
    const auto [it, fresh] = lines_.emplace(run_identity(record, where), line);
    if (fresh) return true;
    if (++duplicates_ <= kShown)
      std::cerr << "columba: warning: " << where << ": run '" << it->first
                << "' is already at line " << it->second << "; this duplicate is ignored\n";
    return false;
  }

 private:
  static constexpr std::size_t kShown = 5;
  std::filesystem::path file_;
  std::map<std::string, std::size_t> lines_;
  std::size_t duplicates_ = 0;
};

std::string system_error(const std::string& what, const std::filesystem::path& file) {
  return what + " '" + file.string() + "': " + std::strerror(errno);
}

}  // namespace

ResultsScan scan_results(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) return {};
  std::ifstream in(file, std::ios::binary);
  if (!in) throw usage_error("cannot read file '" + file.string() + "'");
  return scan_results(in, file);
}

ResultsScan scan_results(std::istream& in, const std::filesystem::path& file) {
  ResultsScan scan;
  std::size_t line_number = 0;
  DuplicateFilter filter(file);
  for (std::string line; std::getline(in, line);) {
    ++line_number;
    if (in.eof()) {  // the file ended before a newline
      scan.torn = "line " + std::to_string(line_number) + " has no newline (an interrupted write)";
      return scan;
    }
    const bool last = in.peek() == std::istream::traits_type::eof();
    const std::string where = file.string() + ":" + std::to_string(line_number);
    nlohmann::json record;
    if (const std::string wrong = parse_record(line, record); !wrong.empty()) {
      if (last) {
        scan.torn =
            "line " + std::to_string(line_number) + " is not a complete record (" + wrong + ")";
        return scan;
      }
      throw usage_error(where + ": not a results record (" + wrong +
                        "); the file is corrupt before its last line");
    }
    check_record(record, where);
    if (filter.first(record, line_number)) scan.records.push_back(std::move(record));
    scan.good_bytes += line.size() + 1;
  }
  return scan;
}

void drop_torn_line(const std::filesystem::path& file, const ResultsScan& scan) {
  if (scan.torn.empty()) return;
  std::filesystem::resize_file(file, scan.good_bytes);
  std::cerr << "columba: " << file.string() << ": " << scan.torn << "; dropped it, "
            << scan.records.size() << " complete runs kept\n";
}

std::vector<nlohmann::json> read_results(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) throw usage_error("no results file '" + file.string() + "'");
  ResultsScan scan = scan_results(file);
  if (!scan.torn.empty())
    std::cerr << "columba: warning: " << file.string() << ": " << scan.torn << "; ignored\n";
  if (scan.records.empty()) throw usage_error("'" + file.string() + "' holds no results");
  return std::move(scan.records);
}

ResultsWriter::ResultsWriter(const std::filesystem::path& file) : file_(file) {
  fd_ = ::open(file.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw Error(system_error("cannot open results file", file));
}

ResultsWriter::~ResultsWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void ResultsWriter::append(const nlohmann::json& record) {
  const std::string line = record.dump() + "\n";
  std::size_t written = 0;
  while (written < line.size()) {
    const ssize_t n = ::write(fd_, line.data() + written, line.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw Error(system_error("cannot write results file", file_));
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd_) != 0) throw Error(system_error("cannot sync results file", file_));
}

}  // namespace columba::campaign
