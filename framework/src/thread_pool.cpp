#include "columba/thread_pool.hpp"

#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace columba {

// Workers sleep on a condition variable between jobs. A job is a generation number plus a shared
// atomic cursor: every thread (the caller included) takes the next index until none is left, so
// uneven task costs balance themselves.
struct ThreadPool::State {
  std::mutex mutex;
  std::condition_variable wake;
  std::condition_variable done;
  std::vector<std::thread> workers;
  std::uint64_t generation = 0;
  bool stopping = false;

  const std::function<void(std::size_t)>* task = nullptr;
  std::size_t count = 0;
  std::atomic<std::size_t> cursor{0};
  std::size_t busy_workers = 0;

  std::mutex error_mutex;
  std::size_t error_index = 0;
  std::exception_ptr error;

  void run_tasks() {
    for (;;) {
      const std::size_t i = cursor.fetch_add(1, std::memory_order_relaxed);
      if (i >= count) return;
      try {
        (*task)(i);
      } catch (...) {
        const std::lock_guard lock(error_mutex);
        if (!error || i < error_index) {
          error = std::current_exception();
          error_index = i;
        }
      }
    }
  }

  void worker_loop() {
    std::uint64_t seen = 0;
    for (;;) {
      {
        std::unique_lock lock(mutex);
        wake.wait(lock, [&] { return stopping || generation != seen; });
        if (stopping) return;
        seen = generation;
      }
      run_tasks();
      {
        const std::lock_guard lock(mutex);
        if (--busy_workers == 0) done.notify_one();
      }
    }
  }
};

int ThreadPool::hardware_threads() {
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : static_cast<int>(n);
}

ThreadPool::ThreadPool(int threads) : state_(std::make_unique<State>()) {
  const int total = threads <= 0 ? hardware_threads() : threads;
  for (int i = 1; i < total; ++i)
    state_->workers.emplace_back([s = state_.get()] { s->worker_loop(); });
}

ThreadPool::~ThreadPool() {
  {
    const std::lock_guard lock(state_->mutex);
    state_->stopping = true;
  }
  state_->wake.notify_all();
  for (auto& worker : state_->workers) worker.join();
}

int ThreadPool::size() const { return static_cast<int>(state_->workers.size()) + 1; }

void ThreadPool::parallel_for(std::size_t count, const std::function<void(std::size_t)>& task) {
  State& s = *state_;
  s.error = nullptr;
  if (s.workers.empty() || count < 2) {
    s.task = &task;
    s.count = count;
    s.cursor.store(0, std::memory_order_relaxed);
    s.run_tasks();
  } else {
    {
      const std::lock_guard lock(s.mutex);
      s.task = &task;
      s.count = count;
      s.cursor.store(0, std::memory_order_relaxed);
      s.busy_workers = s.workers.size();
      ++s.generation;
    }
    s.wake.notify_all();
    s.run_tasks();
    std::unique_lock lock(s.mutex);
    s.done.wait(lock, [&] { return s.busy_workers == 0; });
  }
  if (s.error) std::rethrow_exception(s.error);
}

}  // namespace columba
