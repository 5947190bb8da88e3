#pragma once
// Campaign progress on stderr: on a terminal, one bar redrawn in place (runs done / total, the
// oldest run going with its iteration and how many more are going, elapsed time, ETA); otherwise
// one plain line per finished run, which reads well in a log file or a CI job. Safe to call from
// several threads: the runs of a campaign go side by side (parallel_runs.hpp).

#include <chrono>
#include <cstdint>
#include <iosfwd>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

namespace columba::campaign {

class CampaignProgress {
 public:
  // total: runs in the campaign; done: runs already in the results file.
  CampaignProgress(std::ostream& out, bool terminal, std::size_t total, std::size_t done);

  void started(const std::string& identity);
  void iteration(const std::string& identity, std::int64_t iteration);
  void finished(const std::string& identity, double cost, double seconds);
  // Ends the bar's line.
  void close();

 private:
  void draw_bar();
  std::string timing() const;

  std::mutex mutex_;
  std::ostream& out_;
  bool terminal_;
  std::size_t total_;
  std::size_t done_;
  std::size_t done_here_ = 0;  // finished by this invocation: the basis of the ETA
  std::vector<std::pair<std::string, std::int64_t>> running_;  // identity, iteration; oldest first
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_draw_{};
};

// "1:02:03" or "2:03".
std::string format_duration(double seconds);

}  // namespace columba::campaign
