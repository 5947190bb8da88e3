// The batch evaluator's two measured figures (docs/performance.md):
//   (a) EvaluatorOverhead: the time per evaluation the evaluator adds beyond the function itself,
//       on sphere-30 with N = 150, for 1 and 2 threads (target <= 50 ns);
//   (b) TwoThreadSpeedup: batch evaluation with 2 threads against 1 on a synthetic function of
//       9 us (calibrated at start; eval_us reports what it cost), N = 150 (target >= 1.8x).
// Each benchmark times both sides of its comparison in the same iteration, one right after the
// other, so load from other processes on a shared machine falls on both alike. The figures are
// the counters; the reported time is the evaluator's (a) or the 2-thread batch's (b). Counters
// come twice: from mean times, and ("best_") from the fastest iteration of each side, which is
// what the code costs when no other process got in the way.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include "columba/evaluator.hpp"
#include "columba/random.hpp"
#include "columba/registry.hpp"
#include "columba/thread_pool.hpp"

namespace columba {
namespace {

constexpr Eigen::Index kPopulation = 150;

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

// Total and fastest time of one side of a comparison, one batch per benchmark iteration.
struct Tally {
  double total = 0.0;
  double best = std::numeric_limits<double>::infinity();

  double add(Clock::time_point from, Clock::time_point to) {
    const double s = seconds(from, to);
    total += s;
    best = std::min(best, s);
    return s;
  }
};

Population uniform_population(const Problem& problem) {
  Random random(1);
  Population population(problem.dimension(), kPopulation);
  for (Eigen::Index j = 0; j < kPopulation; ++j) {
    for (Eigen::Index i = 0; i < problem.dimension(); ++i) {
      population(i, j) = random.uniform(problem.bounds().lower(i), problem.bounds().upper(i));
    }
  }
  return population;
}

// A pure function of a chosen cost: a chain of dependent sin() calls, which the compiler can
// neither shorten nor vectorise. The chain length is calibrated once, on the fastest of several
// timings (the least disturbed by other processes), so that one evaluation costs `micros` on this
// machine.
class Busy final : public Problem {
 public:
  explicit Busy(double micros)
      : bounds_{Vector::Constant(30, -1.0), Vector::Constant(30, 1.0)},
        steps_(calibrated_steps(micros)) {}
  std::string name() const override { return "busy"; }
  const Bounds& bounds() const override { return bounds_; }
  double evaluate(ConstVectorRef x) const override { return chain(x, steps_) + 1.0; }

 private:
  static double chain(ConstVectorRef x, int steps) {
    double value = 0.0;
    for (int k = 0; k < steps; ++k) value = std::sin(value + x(k % x.size()));
    return value;
  }

  static int calibrated_steps(double micros) {
    constexpr int kProbe = 20000;
    const Vector x = Vector::Constant(30, 0.5);
    double best = std::numeric_limits<double>::infinity();
    for (int trial = 0; trial < 20; ++trial) {
      const auto start = Clock::now();
      benchmark::DoNotOptimize(chain(x, kProbe));
      best = std::min(best, seconds(start, Clock::now()));
    }
    return std::max(1, static_cast<int>(micros * 1e-6 / best * kProbe));
  }

  Bounds bounds_;
  int steps_;
};

void EvaluatorOverhead(benchmark::State& state) {
  const Registry registry({COLUMBA_BENCH_PLUGIN_DIR});
  const auto sphere = registry.make_problem("sphere", {{"dim", 30}});
  ThreadPool pool(static_cast<int>(state.range(0)));
  Evaluator evaluator(*sphere, Budget{}, &pool);
  const Population population = uniform_population(*sphere);
  Vector costs(kPopulation);
  Tally plain, batched;
  for (auto _ : state) {
    const auto start = Clock::now();
    for (Eigen::Index j = 0; j < kPopulation; ++j) costs(j) = sphere->evaluate(population.col(j));
    benchmark::DoNotOptimize(costs.data());
    benchmark::ClobberMemory();
    const auto middle = Clock::now();
    evaluator.evaluate(population, costs);
    benchmark::DoNotOptimize(costs.data());
    benchmark::ClobberMemory();
    const auto end = Clock::now();
    plain.add(start, middle);
    state.SetIterationTime(batched.add(middle, end));
  }
  const double per_eval = 1e9 / static_cast<double>(kPopulation);  // s per batch -> ns per eval
  const double batches = static_cast<double>(state.iterations());
  state.counters["plain_ns"] = per_eval * plain.total / batches;
  state.counters["evaluator_ns"] = per_eval * batched.total / batches;
  state.counters["overhead_ns"] = per_eval * (batched.total - plain.total) / batches;
  state.counters["best_overhead_ns"] = per_eval * (batched.best - plain.best);
}
BENCHMARK(EvaluatorOverhead)->ArgName("threads")->Arg(1)->Arg(2)->UseManualTime();

void TwoThreadSpeedup(benchmark::State& state) {
  const Busy busy(static_cast<double>(state.range(0)));
  ThreadPool one_thread(1), two_threads(2);
  Evaluator serial(busy, Budget{}, &one_thread), parallel(busy, Budget{}, &two_threads);
  const Population population = uniform_population(busy);
  Vector costs(kPopulation);
  Tally one, two;
  for (auto _ : state) {
    const auto start = Clock::now();
    serial.evaluate(population, costs);
    const auto middle = Clock::now();
    parallel.evaluate(population, costs);
    const auto end = Clock::now();
    one.add(start, middle);
    state.SetIterationTime(two.add(middle, end));
  }
  state.counters["eval_us"] = 1e6 * one.best / static_cast<double>(kPopulation);
  state.counters["speedup"] = one.total / two.total;
  state.counters["best_speedup"] = one.best / two.best;
}
BENCHMARK(TwoThreadSpeedup)->ArgName("cost_us")->Arg(9)->UseManualTime();

}  // namespace
}  // namespace columba

BENCHMARK_MAIN();
