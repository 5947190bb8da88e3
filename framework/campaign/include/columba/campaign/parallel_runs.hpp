#pragma once
// A process's share of a campaign, run side by side: `jobs` worker threads take the next run from
// one list until none is left, each evaluating on its own thread pool of `threads`. Finished
// records are handed to the thread that owns this object (next()), which is the one writer of the
// results: it writes them, or under MPI sends them to rank 0, as soon as they arrive, so a campaign
// interrupted at any moment keeps every run it finished. The record order is the order in which
// runs finish; the records themselves do not depend on it (see schedule.hpp).
//
// When a run fails, no further run is started; the runs already going are finished and handed
// over, then next() rethrows the first failure.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>
#include <vector>

#include "columba/campaign/progress.hpp"
#include "columba/campaign/runner.hpp"
#include "columba/campaign/schedule.hpp"

namespace columba::campaign {

class ParallelRuns {
 public:
  // Starts the workers. progress (may be null) is told when each run starts and sees its
  // iterations; the caller reports finished runs itself. The runner and progress must outlive
  // this object.
  ParallelRuns(const CampaignRunner& runner, std::vector<RunKey> keys, const Schedule& schedule,
               CampaignProgress* progress);
  // Stops taking runs, waits for the runs going to finish, and discards their records.
  ~ParallelRuns();
  ParallelRuns(const ParallelRuns&) = delete;
  ParallelRuns& operator=(const ParallelRuns&) = delete;

  // The next finished record, waiting at most `timeout`; nothing when none arrived in time or
  // every record has been handed over. Rethrows a run's failure once the other runs going have
  // finished and their records have been handed over.
  std::optional<nlohmann::json> next(std::chrono::milliseconds timeout);
  // True once every run's record has been handed over.
  bool done() const;

  // The number of worker threads (at most the number of runs).
  int jobs() const { return static_cast<int>(workers_.size()); }

 private:
  void work(int threads);
  std::optional<RunKey> take();
  void fail(std::exception_ptr error, bool was_running);
  void stop_and_join();

  const CampaignRunner& runner_;
  const std::vector<RunKey> keys_;
  CampaignProgress* progress_;

  mutable std::mutex mutex_;
  std::condition_variable arrived_;
  std::size_t next_key_ = 0;     // the next run to start
  std::size_t handed_over_ = 0;  // records returned by next()
  std::size_t running_ = 0;      // workers inside a run
  bool stopping_ = false;
  std::deque<nlohmann::json> finished_;
  std::exception_ptr failure_;
  std::atomic<bool> abandoned_{false};  // set by the destructor: runs going stop at once
  std::vector<std::thread> workers_;
};

}  // namespace columba::campaign
