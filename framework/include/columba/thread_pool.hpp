#pragma once
// A fixed pool of worker threads for batch evaluation. The calling thread works too, so a pool of
// size 1 runs everything inline with no synchronisation at all.
//
// A batch (parallel_for) returns as soon as its last task has finished: the caller takes tasks
// like any worker, and it never waits for a worker that has nothing left to do (a worker the
// scheduler has not woken yet simply finds the batch finished and goes back to sleep). On a
// loaded machine a batch therefore takes at most as long as the caller doing it alone plus the
// tasks already started elsewhere.

#include <cstddef>
#include <functional>
#include <memory>

namespace columba {

class ThreadPool {
 public:
  // The most threads a pool may have, the caller included. More threads than cores only add
  // switching; the cap turns a typo (`--threads 999999`) into a usage error instead of a process
  // that spends seconds starting threads until the system refuses one.
  static constexpr int kMaxThreads = 256;

  // threads: total number of threads including the caller, 1..kMaxThreads; 0 means every core
  // this process may run on (hardware_threads(), capped at kMaxThreads). Anything else is a usage
  // error naming the limit. If the system refuses to start a thread, the threads already started
  // are stopped and joined and an Error (a failure) says which thread could not be started.
  explicit ThreadPool(int threads = 0);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const;

  // Calls task(i) for every i in [0, count), spread over the pool; returns when all are done.
  // Which thread runs which i is unspecified, so task(i) must write only its own slot. If tasks
  // throw, the exception of the lowest i is rethrown here (deterministically) after all finish.
  // One caller at a time: a pool serves one run.
  void parallel_for(std::size_t count, const std::function<void(std::size_t)>& task);

  // The number of cores this process may run on (its CPU affinity, which taskset, cpusets and
  // batch schedulers set), at least 1.
  static int hardware_threads();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace columba
