#include "columba/campaign/results.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iostream>

#include "columba/error.hpp"

namespace columba::campaign {

namespace {

bool parse_record(const std::string& line, nlohmann::json& record) {
  record = nlohmann::json::parse(line, nullptr, false);
  return !record.is_discarded() && record.is_object();
}

std::string system_error(const std::string& what, const std::filesystem::path& file) {
  return what + " '" + file.string() + "': " + std::strerror(errno);
}

}  // namespace

ResultsScan scan_results(const std::filesystem::path& file) {
  ResultsScan scan;
  if (!std::filesystem::exists(file)) return scan;
  std::ifstream in(file, std::ios::binary);
  if (!in) throw usage_error("cannot read file '" + file.string() + "'");
  std::size_t line_number = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_number;
    if (in.eof()) {  // the file ended before a newline
      scan.torn = "line " + std::to_string(line_number) + " has no newline (an interrupted write)";
      return scan;
    }
    const bool last = in.peek() == std::ifstream::traits_type::eof();
    nlohmann::json record;
    if (!parse_record(line, record)) {
      if (last) {
        scan.torn = "line " + std::to_string(line_number) + " is not a JSON object";
        return scan;
      }
      throw Error(file.string() + ":" + std::to_string(line_number) +
                  ": not a JSON record (the file is corrupt before its last line)");
    }
    scan.records.push_back(std::move(record));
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
