// The pso solver, loaded through the registry and run with run_solver(): convergence on sphere-30,
// bit-for-bit reproducibility across thread counts, every budget kind, pipeline starts and option
// errors.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "columba/error.hpp"
#include "columba/run.hpp"
#include "columba/thread_pool.hpp"
#include "test_support.hpp"

namespace columba {
namespace {

struct PsoRun {
  std::string problem = "sphere";
  int dim = 30;
  nlohmann::json solver_options = nlohmann::json::object();
  std::uint64_t seed = 1;
  Budget budget;
  ThreadPool* pool = nullptr;
  std::vector<Vector> start;
};

Result run(const PsoRun& setup) {
  const Registry& registry = test::bundled_registry();
  const auto problem = registry.make_problem(setup.problem, {{"dim", setup.dim}});
  const auto solver = registry.make_solver("pso", setup.solver_options);
  RunSettings settings;
  settings.seed = setup.seed;
  settings.budget = setup.budget;
  settings.pool = setup.pool;
  return run_solver(*problem, *solver, setup.start, settings);
}

std::string option_error(const nlohmann::json& options) {
  try {
    test::bundled_registry().make_solver("pso", options);
  } catch (const Error& e) {
    EXPECT_TRUE(e.is_usage()) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "options accepted: " << options.dump();
  return {};
}

// The paper's 200 iterations (30 150 evaluations) leave sphere-30 near 1e-4; here the evaluation
// budget is the binding limit, and the target ends each run as soon as it succeeds.
TEST(Pso, ReachesSphere30Below1e8Within200000EvaluationsFor10Seeds) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    PsoRun setup;
    setup.seed = seed;
    setup.solver_options = {{"iterations", 200000 / 150 + 1}};
    setup.budget.evaluations = 200000;
    setup.budget.target = 1e-8;
    const Result result = run(setup);
    EXPECT_EQ(result.stop_reason, StopReason::target) << "seed " << seed;
    EXPECT_LT(result.best_cost, 1e-8) << "seed " << seed;
    EXPECT_LE(result.evaluations, 200000) << "seed " << seed;
  }
}

TEST(Pso, SameSeedGivesTheSameRunOnOneAndTwoThreads) {
  ThreadPool one(1), two(2);
  PsoRun setup;
  setup.problem = "rastrigin";
  setup.dim = 10;
  setup.solver_options = {{"iterations", 60}};
  setup.seed = 42;
  setup.pool = &one;
  const Result a = run(setup);
  setup.pool = &two;
  const Result b = run(setup);
  EXPECT_TRUE(a.best_x == b.best_x);
  EXPECT_EQ(a.best_cost, b.best_cost);
  ASSERT_EQ(a.trace.size(), b.trace.size());
  for (std::size_t k = 0; k < a.trace.size(); ++k) {
    EXPECT_EQ(a.trace[k].evaluations, b.trace[k].evaluations) << "row " << k;
    EXPECT_EQ(a.trace[k].best_cost, b.trace[k].best_cost) << "row " << k;
  }
  setup.seed = 43;
  EXPECT_FALSE(run(setup).best_x == a.best_x) << "the seed has no effect";
}

// The initial swarm, then one batch per iteration, as the pigeon solvers count them.
TEST(Pso, RunsItsOwnScheduleOfNTimesIterationsPlusOneEvaluations) {
  PsoRun setup;
  setup.solver_options = {{"population", 20}, {"iterations", 10}};
  const Result result = run(setup);
  EXPECT_EQ(result.stop_reason, StopReason::finished);
  EXPECT_EQ(result.iterations, 10);
  EXPECT_EQ(result.evaluations, 220);
  ASSERT_EQ(result.trace.size(), 10u);
  for (std::size_t k = 0; k < result.trace.size(); ++k) {
    EXPECT_EQ(result.trace[k].iteration, static_cast<std::int64_t>(k) + 1);
    EXPECT_EQ(result.trace[k].evaluations, 20 * (static_cast<std::int64_t>(k) + 2));
    EXPECT_EQ(result.trace[k].population, 20);
    if (k > 0) {
      EXPECT_LE(result.trace[k].best_cost, result.trace[k - 1].best_cost);
    }
  }
  EXPECT_EQ(result.trace.back().best_cost, result.best_cost);
}

TEST(Pso, StopsAtTheEvaluationBudget) {
  PsoRun setup;
  setup.budget.evaluations = 1000;  // not a multiple of N = 150: the last batch is cut short
  const Result result = run(setup);
  EXPECT_EQ(result.stop_reason, StopReason::evaluations);
  EXPECT_EQ(result.evaluations, 1000);
}

TEST(Pso, StopsAtTheIterationBudget) {
  PsoRun setup;
  setup.budget.iterations = 5;
  const Result result = run(setup);
  EXPECT_EQ(result.stop_reason, StopReason::iterations);
  EXPECT_EQ(result.iterations, 5);
  EXPECT_EQ(result.evaluations, (1 + 5) * 150);
}

TEST(Pso, StopsAtTheTimeBudget) {
  PsoRun setup;
  setup.solver_options = {{"iterations", 10000000}};  // the most it accepts
  setup.budget.seconds = 0.2;
  const Result result = run(setup);
  EXPECT_EQ(result.stop_reason, StopReason::seconds);
  EXPECT_GE(result.seconds, 0.2);
  EXPECT_LT(result.seconds, 10.0);
}

TEST(Pso, StopsAtTheTarget) {
  PsoRun setup;
  setup.budget.target = 1e-3;
  const Result result = run(setup);
  EXPECT_EQ(result.stop_reason, StopReason::target);
  EXPECT_LE(result.best_cost, 1e-3);
  EXPECT_LT(result.evaluations, 30000);
}

TEST(Pso, FindsANegativeOptimum) {
  PsoRun setup;
  setup.problem = "styblinski_tang";
  setup.dim = 2;
  const Result result = run(setup);
  EXPECT_NEAR(result.best_cost, -2 * 39.16616570377142, 1e-6);
}

TEST(Pso, StartReplacesTheWorstInitialParticle) {
  PsoRun setup;
  setup.budget.evaluations = 150;  // the initial swarm only
  const Result cold = run(setup);
  EXPECT_GT(cold.best_cost, 1.0);
  setup.budget.evaluations = 150 + 1;          // and the start
  setup.start = {Vector::Constant(30, 5.12)};  // worse than any initial particle
  const Result poor = run(setup);
  EXPECT_EQ(poor.best_cost, cold.best_cost) << "the start displaced a good particle";
  EXPECT_TRUE(poor.best_x == cold.best_x);
  setup.start = {Vector::Zero(30)};
  const Result good = run(setup);
  EXPECT_EQ(good.best_cost, 0.0);
  EXPECT_TRUE(good.best_x == Vector::Zero(30));
  EXPECT_EQ(good.evaluations, 150 + 1);
}

TEST(Pso, RejectsAStartOfTheWrongDimension) {
  PsoRun setup;
  setup.start = {Vector::Zero(29)};
  try {
    run(setup);
    FAIL() << "a 29-entry start was accepted for sphere-30";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("start"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("29"), std::string::npos) << e.what();
  }
}

TEST(Pso, RejectsBadOptionsNamingTheKey) {
  EXPECT_NE(option_error({{"population", 1}}).find("'population'"), std::string::npos);
  EXPECT_NE(option_error({{"w", -0.1}}).find("'w'"), std::string::npos);
  EXPECT_NE(option_error({{"vmax_fraction", 0.0}}).find("'vmax_fraction'"), std::string::npos);
  const std::string unknown = option_error({{"swarm", 10}});
  EXPECT_NE(unknown.find("'swarm'"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("population"), std::string::npos) << "valid keys not listed: " << unknown;
}

TEST(Pso, WithoutIterationsRunsThePapers200OrUntilTheBudget) {
  PsoRun setup;
  setup.solver_options = {{"population", 10}};
  const Result unbudgeted = run(setup);
  EXPECT_EQ(unbudgeted.iterations, 200);
  EXPECT_EQ(unbudgeted.stop_reason, StopReason::finished);
  setup.budget.evaluations = 5000;
  const Result budgeted = run(setup);
  EXPECT_EQ(budgeted.evaluations, 5000);
  EXPECT_EQ(budgeted.stop_reason, StopReason::evaluations);
  setup.solver_options["iterations"] = 20;
  const Result explicit_iterations = run(setup);
  EXPECT_EQ(explicit_iterations.iterations, 20);
  EXPECT_EQ(explicit_iterations.evaluations, 10 * 21);
}

TEST(Pso, DeclaresThePaperDefaults) {
  const Options options =
      test::bundled_registry().resolve_options(ComponentKind::solver, "pso", nullptr);
  EXPECT_EQ(options.integer("population"), 150);
  EXPECT_FALSE(options.has("iterations")) << "unset: 200, or until the budget";
  EXPECT_EQ(options.real("w"), 0.7298);
  EXPECT_EQ(options.real("c1"), 1.49618);
  EXPECT_EQ(options.real("c2"), 1.49618);
  EXPECT_EQ(options.real("vmax_fraction"), 0.5);
  EXPECT_EQ(test::bundled_registry().make_solver("pso")->name(), "pso");
}

}  // namespace
}  // namespace columba
