// What a solver costs beyond the problem it solves (docs/performance.md):
//   SolverOverhead/<solver>: one run of each swarm at the paper's settings (N = 150, 200
//       iterations) on sphere-90, whose cost is tens of nanoseconds; the figure is the run's time
//       per evaluation minus the cost's own time per evaluation (target <= 0.4 us).
//   PaperRun/<map>: one paper-settings AOQPIO run on a bundled map; the figure is the run's time
//       over (evaluations x the cost's own time) (target <= 1.15).
// The cost's own time is measured on exactly the points the run evaluated, in the same order: a
// first run records them through a recording problem, then each benchmark iteration times a
// replay of the points and the run itself, one right after the other, so load from other
// processes falls on both alike; both sides are timed in the thread's CPU time. Counters come from
// totals ("mean") and from the fastest iteration of each side ("best").
//
// Run: build/tests/bin/solver_bench --benchmark_repetitions=5
// --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <ctime>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "columba/registry.hpp"
#include "columba/run.hpp"

namespace columba {
namespace {

// The calling thread's CPU time: the runs are single-threaded, and on a shared machine CPU time
// leaves out the time other processes held the core.
struct ThreadClock {
  using time_point = double;
  static double now() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
  }
};
using Clock = ThreadClock;

const Registry& registry() {
  static const Registry loaded({COLUMBA_BENCH_PLUGIN_DIR});
  return loaded;
}

// Forwards evaluate() to another problem and keeps a copy of every point, so the points a run
// evaluated can be replayed against the cost alone.
class RecordingProblem final : public Problem {
 public:
  explicit RecordingProblem(const Problem& inner) : inner_(inner) {}
  std::string name() const override { return inner_.name(); }
  const Bounds& bounds() const override { return inner_.bounds(); }
  double evaluate(ConstVectorRef x) const override {
    points_.emplace_back(x);
    return inner_.evaluate(x);
  }
  const std::vector<Vector>& points() const { return points_; }

 private:
  const Problem& inner_;
  mutable std::vector<Vector> points_;
};

struct Case {
  std::shared_ptr<Problem> problem;
  std::shared_ptr<Solver> solver;
  std::vector<Vector> points;  // what one run evaluates, in order
};

Case make_case(const std::string& problem, const nlohmann::json& problem_options,
               const std::string& solver, const nlohmann::json& solver_options) {
  Case c{registry().make_problem(problem, problem_options),
         registry().make_solver(solver, solver_options),
         {}};
  RecordingProblem recording(*c.problem);
  run_solver(recording, *c.solver, {}, RunSettings{});
  c.points = recording.points();
  return c;
}

// campaigns/paper.json's settings.
nlohmann::json paper_options(const std::string& solver) {
  if (solver == "pso") return {{"population", 150}, {"iterations", 200}};
  nlohmann::json options = {{"population", 150}, {"Nc1", 150}, {"Nc2", 200}};
  if (solver != "pio") options["q"] = 0.5;
  if (solver == "aoqpio") options.update({{"w", 0.8}, {"s", 0.5}, {"a", 1}, {"b", 100}});
  return options;
}

// Times a replay of the recorded points and one run, side by side, every iteration.
struct SideBySide {
  double run_total = 0, cost_total = 0;
  double run_best = std::numeric_limits<double>::infinity();
  double cost_best = std::numeric_limits<double>::infinity();
  std::int64_t iterations = 0;

  void measure(const Case& c) {
    auto from = Clock::now();
    double sink = 0;
    for (const Vector& x : c.points) sink += c.problem->evaluate(x);
    benchmark::DoNotOptimize(sink);
    auto to = Clock::now();
    add(cost_total, cost_best, from, to);
    from = Clock::now();
    benchmark::DoNotOptimize(run_solver(*c.problem, *c.solver, {}, RunSettings{}).best_cost);
    to = Clock::now();
    add(run_total, run_best, from, to);
    ++iterations;
  }

  static void add(double& total, double& best, Clock::time_point from, Clock::time_point to) {
    const double s = to - from;
    total += s;
    best = std::min(best, s);
  }
};

void BM_SolverOverhead(benchmark::State& state, const std::string& solver) {
  const Case c = make_case("sphere", {{"dim", 90}}, solver, paper_options(solver));
  SideBySide timing;
  for (auto _ : state) timing.measure(c);
  const double evaluations = static_cast<double>(c.points.size());
  const double n = static_cast<double>(timing.iterations);
  state.counters["evaluations"] = evaluations;
  state.counters["cost_ns_per_eval"] = 1e9 * timing.cost_total / n / evaluations;
  state.counters["outside_us_per_eval"] =
      1e6 * (timing.run_total - timing.cost_total) / n / evaluations;
  state.counters["best_outside_us_per_eval"] =
      1e6 * (timing.run_best - timing.cost_best) / evaluations;
}

void BM_PaperRun(benchmark::State& state, const std::string& map) {
  const Case c = make_case("uav_path", {{"map", map}}, "aoqpio", paper_options("aoqpio"));
  SideBySide timing;
  for (auto _ : state) timing.measure(c);
  state.counters["evaluations"] = static_cast<double>(c.points.size());
  state.counters["run_over_cost"] = timing.run_total / timing.cost_total;
  state.counters["best_run_over_cost"] = timing.run_best / timing.cost_best;
  state.counters["cost_ns_per_eval"] = 1e9 * timing.cost_total /
                                       static_cast<double>(timing.iterations) /
                                       static_cast<double>(c.points.size());
}

BENCHMARK_CAPTURE(BM_SolverOverhead, pso, std::string("pso"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SolverOverhead, pio, std::string("pio"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SolverOverhead, qpio, std::string("qpio"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SolverOverhead, aoqpio, std::string("aoqpio"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PaperRun, map1, std::string("map1"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PaperRun, map2, std::string("map2"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PaperRun, map3, std::string("map3"))->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace columba

BENCHMARK_MAIN();
