#include "columba/campaign/parallel_runs.hpp"

#include <algorithm>
#include <atomic>
#include <string>
#include <system_error>

#include "columba/error.hpp"
#include "columba/thread_pool.hpp"

namespace columba::campaign {

namespace {

// What a run going on a worker reports: its iterations to the progress display (if any); and it
// stops when the ParallelRuns is destroyed early (the writer failed), its record then unwanted.
class RunWatcher final : public Observer {
 public:
  RunWatcher(CampaignProgress* progress, std::string identity, const std::atomic<bool>& abandoned)
      : progress_(progress), identity_(std::move(identity)), abandoned_(abandoned) {}

  bool on_iteration(const TraceRow& row) override {
    if (progress_ != nullptr) progress_->iteration(identity_, row.iteration);
    return !abandoned_.load(std::memory_order_relaxed);
  }

 private:
  CampaignProgress* progress_;
  std::string identity_;
  const std::atomic<bool>& abandoned_;
};

}  // namespace

ParallelRuns::ParallelRuns(const CampaignRunner& runner, std::vector<RunKey> keys,
                           const Schedule& schedule, CampaignProgress* progress)
    : runner_(runner), keys_(std::move(keys)), progress_(progress) {
  const std::size_t jobs =
      std::min(static_cast<std::size_t>(std::max(schedule.jobs, 1)), keys_.size());
  try {
    for (std::size_t i = 0; i < jobs; ++i)
      workers_.emplace_back([this, threads = schedule.threads] { work(threads); });
  } catch (const std::system_error& e) {
    const std::size_t started = workers_.size();
    abandoned_ = true;
    stop_and_join();
    throw Error("cannot start campaign worker " + std::to_string(started + 1) + " of " +
                std::to_string(jobs) + ": " + e.what() + " (ask for fewer --jobs)");
  }
}

ParallelRuns::~ParallelRuns() {
  abandoned_ = true;
  stop_and_join();
}

void ParallelRuns::stop_and_join() {
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  for (auto& worker : workers_)
    if (worker.joinable()) worker.join();
}

std::optional<RunKey> ParallelRuns::take() {
  const std::lock_guard lock(mutex_);
  if (stopping_ || next_key_ == keys_.size()) return std::nullopt;
  ++running_;
  return keys_[next_key_++];
}

void ParallelRuns::fail(std::exception_ptr error, bool was_running) {
  {
    const std::lock_guard lock(mutex_);
    if (!failure_) failure_ = std::move(error);
    stopping_ = true;
    if (was_running) --running_;
  }
  arrived_.notify_all();
}

void ParallelRuns::work(int threads) {
  std::unique_ptr<ThreadPool> pool;
  try {
    pool = std::make_unique<ThreadPool>(threads);
  } catch (...) {
    return fail(std::current_exception(), false);
  }
  while (const auto key = take()) {
    const std::string identity = run_identity(runner_.campaign(), *key);
    if (progress_ != nullptr) progress_->started(identity);
    RunWatcher watcher(progress_, identity, abandoned_);
    nlohmann::json record;
    try {
      record = runner_.run(*key, pool.get(), &watcher);
    } catch (...) {
      return fail(std::current_exception(), true);
    }
    {
      const std::lock_guard lock(mutex_);
      finished_.push_back(std::move(record));
      --running_;
    }
    arrived_.notify_all();
  }
}

std::optional<nlohmann::json> ParallelRuns::next(std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  const auto failed = [&] { return failure_ && running_ == 0; };
  arrived_.wait_for(lock, timeout,
                    [&] { return !finished_.empty() || failed() || handed_over_ == keys_.size(); });
  if (!finished_.empty()) {
    nlohmann::json record = std::move(finished_.front());
    finished_.pop_front();
    ++handed_over_;
    return record;
  }
  if (failed()) std::rethrow_exception(failure_);
  return std::nullopt;
}

bool ParallelRuns::done() const {
  const std::lock_guard lock(mutex_);
  return handed_over_ == keys_.size();
}

}  // namespace columba::campaign
