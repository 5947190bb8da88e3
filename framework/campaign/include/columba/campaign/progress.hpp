#pragma once
// Campaign progress on stderr: on a terminal, one bar redrawn in place (runs done / total, the
// current problem and pipeline, its iteration, elapsed time, ETA); otherwise one plain line per
// finished run, which reads well in a log file or a CI job.

#include <chrono>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>

#include "columba/observer.hpp"

namespace columba::campaign {

class CampaignProgress {
 public:
  // total: runs in the campaign; done: runs already in the results file.
  CampaignProgress(std::ostream& out, bool terminal, std::size_t total, std::size_t done);

  void started(const std::string& identity);
  void iteration(std::int64_t iteration);
  void finished(const std::string& identity, double cost, double seconds);
  // Ends the bar's line.
  void close();

 private:
  void draw_bar();
  std::string timing() const;

  std::ostream& out_;
  bool terminal_;
  std::size_t total_;
  std::size_t done_;
  std::size_t done_here_ = 0;  // finished by this invocation: the basis of the ETA
  std::string current_;
  std::int64_t iteration_ = 0;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_draw_{};
};

// Feeds a run's iterations to the progress display and calls `tick` after each (the MPI root
// collects finished runs from other ranks there).
class ProgressObserver : public Observer {
 public:
  ProgressObserver(CampaignProgress& progress, std::function<void()> tick)
      : progress_(progress), tick_(std::move(tick)) {}
  bool on_iteration(const TraceRow& row) override;

 private:
  CampaignProgress& progress_;
  std::function<void()> tick_;
};

// "1:02:03" or "2:03".
std::string format_duration(double seconds);

}  // namespace columba::campaign
