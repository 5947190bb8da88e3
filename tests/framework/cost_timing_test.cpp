// Timing the problem's own work (RunSettings::time_cost): on a problem whose every call spins a
// known time, the evaluator's cost_seconds holds at least that time per call and never the time
// spent outside the problem; batches, gradients, residuals, constraints and a solver's CostClock
// are timed; nothing is timed by default; runs, pipelines and records carry cost_seconds.
//
// The bounds hold on a loaded machine: a spin of t lasts at least t of wall time (lower bound),
// and work done outside the problem, which lasts at least its own spin, is never counted, so
// cost_seconds <= elapsed − outside (an upper bound that load only loosens).

#include <gtest/gtest.h>

#include <chrono>

#include "columba/evaluator.hpp"
#include "columba/pipeline.hpp"
#include "columba/run.hpp"
#include "framework_test_support.hpp"
#include "test_support.hpp"

namespace columba {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kCall = 1e-3;  // seconds each call into the problem spins

void spin(double seconds) {
  const auto end = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                      std::chrono::duration<double>(seconds));
  while (Clock::now() < end) {
  }
}

// Every capability, each call spinning kCall.
class Spinning final : public Problem {
 public:
  std::string name() const override { return "spinning"; }
  const Bounds& bounds() const override { return bounds_; }
  double evaluate(ConstVectorRef x) const override {
    spin(kCall);
    return x.squaredNorm();
  }
  bool has_gradient() const override { return true; }
  double evaluate_with_gradient(ConstVectorRef x, VectorRef gradient) const override {
    gradient = 2 * x;
    return evaluate(x);
  }
  bool has_least_squares() const override { return true; }
  Eigen::Index residual_count() const override { return 2; }
  void residuals(ConstVectorRef x, VectorRef r, double*) const override {
    spin(kCall);
    r = x;
  }
  bool has_constraints() const override { return true; }
  Eigen::Index constraint_count() const override { return 1; }
  ConstrainedValue evaluate_constrained(ConstVectorRef x, VectorRef g) const override {
    g[0] = x[0] - 1;
    const double cost = evaluate(x);
    return {cost, cost};
  }

 private:
  Bounds bounds_{Vector::Constant(2, -1.0), Vector::Constant(2, 1.0)};
};

const Vector kPoint = Vector::Constant(2, 0.5);

TEST(CostTiming, CountsEveryCallIntoTheProblemAndNothingOutsideIt) {
  const Spinning problem;
  Evaluator evaluator(problem, {}, nullptr, true);
  ASSERT_TRUE(evaluator.times_cost());
  constexpr int calls = 20;
  for (int i = 0; i < calls; ++i) {
    evaluator.evaluate(kPoint);
    spin(kCall);  // the solver's own work
  }
  EXPECT_GE(evaluator.cost_seconds(), calls * kCall);
  EXPECT_LE(evaluator.cost_seconds(), evaluator.elapsed_seconds() - calls * kCall);
}

TEST(CostTiming, EveryKindOfCallAndASolversCostClockAreTimed) {
  const Spinning problem;
  ThreadPool pool(2);
  Evaluator evaluator(problem, {}, &pool, true);
  Vector gradient(2), residuals(2), g(1), objectives(4), violations(4);
  evaluator.evaluate_with_gradient(kPoint, gradient);
  evaluator.residuals(kPoint, residuals, nullptr);
  evaluator.evaluate_constrained(kPoint, g);
  const Population population = Population::Constant(2, 4, 0.25);
  evaluator.evaluate_constrained_batch(population, objectives, violations);
  evaluator.evaluate_batch(population);
  {
    const Evaluator::CostClock clock(evaluator);  // a planner's calls into its path form
    spin(kCall);
  }
  // Three single calls, the clock, and two batches of four columns on two threads (at least
  // two columns' time each, run side by side).
  EXPECT_GE(evaluator.cost_seconds(), (3 + 1 + 2 * 2) * kCall);
  EXPECT_LE(evaluator.cost_seconds(), evaluator.elapsed_seconds());
}

TEST(CostTiming, IsOffByDefault) {
  const Spinning problem;
  Evaluator evaluator(problem, {}, nullptr);
  EXPECT_FALSE(evaluator.times_cost());
  evaluator.evaluate(kPoint);
  {
    const Evaluator::CostClock clock(evaluator);
    spin(kCall);
  }
  EXPECT_EQ(evaluator.cost_seconds(), 0.0);
}

const Registry& probes() { return test::registry_with_probes(); }

PipelineSpec two_random_searches() {
  PipelineSpec spec = parse_pipeline("random_search -> random_search");
  for (auto& stage : spec.stages) stage.options = {{"batch", 3}, {"iterations", 4}};
  return spec;
}

TEST(CostTiming, RunsPipelinesAndRecordsCarryCostSecondsWhenAsked) {
  const Spinning problem;
  RunSettings settings;
  settings.time_cost = true;
  const PipelineSpec spec = two_random_searches();
  const PipelineResult out = run_pipeline(probes(), problem, spec, settings);
  ASSERT_TRUE(out.result.cost_seconds.has_value());
  double stages = 0;
  for (const StageResult& stage : out.stages) {
    ASSERT_TRUE(stage.cost_seconds.has_value());
    EXPECT_GE(*stage.cost_seconds, static_cast<double>(stage.evaluations) * kCall);
    EXPECT_LE(*stage.cost_seconds, stage.seconds);
    stages += *stage.cost_seconds;
  }
  EXPECT_EQ(*out.result.cost_seconds, stages);
  EXPECT_LE(*out.result.cost_seconds, out.result.seconds);
  EXPECT_EQ(to_json(out.stages[0])["cost_seconds"].get<double>(), *out.stages[0].cost_seconds);

  settings.time_cost = false;
  const PipelineResult plain = run_pipeline(probes(), problem, spec, settings);
  EXPECT_FALSE(plain.result.cost_seconds.has_value());
  EXPECT_FALSE(plain.stages[0].cost_seconds.has_value());
  EXPECT_FALSE(to_json(plain.stages[0]).contains("cost_seconds"));
}

}  // namespace
}  // namespace columba
