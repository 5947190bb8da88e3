#pragma once
// A fixed pool of worker threads for batch evaluation. The calling thread works too, so a pool of
// size 1 runs everything inline with no synchronisation at all.

#include <cstddef>
#include <functional>
#include <memory>

namespace columba {

class ThreadPool {
 public:
  // threads: total number of threads including the caller; 0 means all hardware threads.
  explicit ThreadPool(int threads = 0);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const;

  // Calls task(i) for every i in [0, count), spread over the pool; returns when all are done.
  // Which thread runs which i is unspecified, so task(i) must write only its own slot. If tasks
  // throw, the exception of the lowest i is rethrown here (deterministically) after all finish.
  void parallel_for(std::size_t count, const std::function<void(std::size_t)>& task);

  static int hardware_threads();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace columba
