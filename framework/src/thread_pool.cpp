#include "columba/thread_pool.hpp"

#include <sched.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "columba/error.hpp"

namespace columba {

namespace {

// How long a thread keeps checking, before it sleeps, for what it waits on: a worker for the next
// batch, the caller for the last task of its batch. Solvers call batch after batch with a short
// update in between, and a thread that is still awake takes the next batch at once, where waking a
// sleeping one costs tens of microseconds (a 9 us cost at N = 150 takes 0.7 ms on two threads).
// Short enough to cost little on a machine shared with other work.
constexpr auto kSpin = std::chrono::microseconds(50);

// True once ready() holds, checked for at most kSpin.
template <class Ready>
bool spin_until(Ready&& ready) {
  const auto until = std::chrono::steady_clock::now() + kSpin;
  do {
    for (int i = 0; i < 64; ++i)
      if (ready()) return true;
    std::this_thread::yield();
  } while (std::chrono::steady_clock::now() < until);
  return ready();
}

// One parallel_for call. Every thread (the caller included) claims the next index from `cursor`
// until none is left, so uneven task costs balance themselves. Each batch is a fresh object shared
// by the threads that joined it: a worker that wakes late still holds its batch, finds the cursor
// past the end and never touches the task (which may be gone) or a later batch's cursor.
struct Batch {
  Batch(const std::function<void(std::size_t)>& task, std::size_t count)
      : task(task), count(count) {}

  const std::function<void(std::size_t)>& task;
  const std::size_t count;
  std::atomic<std::size_t> cursor{0};
  std::atomic<std::size_t> finished{0};

  std::mutex error_mutex;
  std::size_t error_index = 0;
  std::exception_ptr error;

  // Runs tasks until none is left to claim; true when this thread finished the batch's last one.
  bool work() {
    std::size_t done_here = 0;
    for (;;) {
      const std::size_t i = cursor.fetch_add(1, std::memory_order_relaxed);
      if (i >= count) break;
      run(i);
      ++done_here;
    }
    // acq_rel: the tasks' writes happen before the caller sees the count complete.
    return done_here > 0 &&
           finished.fetch_add(done_here, std::memory_order_acq_rel) + done_here == count;
  }

  bool complete() const { return finished.load(std::memory_order_acquire) == count; }

 private:
  void run(std::size_t i) {
    try {
      task(i);
    } catch (...) {
      const std::lock_guard lock(error_mutex);
      if (!error || i < error_index) {
        error = std::current_exception();
        error_index = i;
      }
    }
  }
};

}  // namespace

// Workers wait on `wake` between batches (after spinning briefly); a new batch bumps
// `generation`, written under the mutex. The thread that finishes a batch's last task signals
// `done` under the mutex, so the caller, which checks completion under the same mutex, cannot
// miss it.
struct ThreadPool::State {
  std::mutex mutex;
  std::condition_variable wake;
  std::condition_variable done;
  std::vector<std::thread> workers;
  std::atomic<std::uint64_t> generation{0};
  std::atomic<bool> stopping{false};
  std::shared_ptr<Batch> batch;

  bool news(std::uint64_t seen) const {
    return stopping.load(std::memory_order_acquire) ||
           generation.load(std::memory_order_acquire) != seen;
  }

  void worker_loop() {
    std::uint64_t seen = 0;
    for (;;) {
      spin_until([&] { return news(seen); });
      std::shared_ptr<Batch> mine;
      {
        std::unique_lock lock(mutex);
        wake.wait(lock, [&] { return news(seen); });
        if (stopping) return;
        seen = generation;
        mine = batch;
      }
      if (mine->work()) {
        const std::lock_guard lock(mutex);
        done.notify_all();
      }
    }
  }

  void stop() {
    {
      const std::lock_guard lock(mutex);
      stopping = true;
    }
    wake.notify_all();
    for (auto& worker : workers)
      if (worker.joinable()) worker.join();
  }
};

int ThreadPool::hardware_threads() {
  cpu_set_t allowed;
  CPU_ZERO(&allowed);
  if (sched_getaffinity(0, sizeof allowed, &allowed) == 0 && CPU_COUNT(&allowed) > 0)
    return CPU_COUNT(&allowed);
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : static_cast<int>(n);
}

ThreadPool::ThreadPool(int threads) : state_(std::make_unique<State>()) {
  if (threads < 0 || threads > kMaxThreads)
    throw usage_error("a thread pool of " + std::to_string(threads) + " threads: give 1 to " +
                      std::to_string(kMaxThreads) +
                      " (ThreadPool::kMaxThreads), or 0 for every core");
  const int total = threads == 0 ? std::min(hardware_threads(), kMaxThreads) : threads;
  state_->workers.reserve(static_cast<std::size_t>(total - 1));
  try {
    for (int i = 1; i < total; ++i)
      state_->workers.emplace_back([s = state_.get()] { s->worker_loop(); });
  } catch (const std::system_error& e) {
    const std::size_t started = state_->workers.size();
    state_->stop();  // a joinable std::thread destroyed would std::terminate()
    throw Error("cannot start thread " + std::to_string(started + 2) + " of " +
                std::to_string(total) + " of the thread pool: " + e.what() +
                " (the system's thread or memory limit; ask for fewer threads)");
  }
}

ThreadPool::~ThreadPool() { state_->stop(); }

int ThreadPool::size() const { return static_cast<int>(state_->workers.size()) + 1; }

void ThreadPool::parallel_for(std::size_t count, const std::function<void(std::size_t)>& task) {
  State& s = *state_;
  auto batch = std::make_shared<Batch>(task, count);
  if (!s.workers.empty() && count > 1) {
    {
      const std::lock_guard lock(s.mutex);
      s.batch = batch;
      s.generation.fetch_add(1, std::memory_order_release);
    }
    s.wake.notify_all();
  }
  if (!batch->work() && !spin_until([&] { return batch->complete(); })) {
    std::unique_lock lock(s.mutex);
    s.done.wait(lock, [&] { return batch->complete(); });
  }
  if (batch->error) std::rethrow_exception(batch->error);
}

}  // namespace columba
