// Context and run_solver: each budget kind stops a run with its own stop reason, observers are
// told and can stop it, the trace is well formed, and the errors run_solver raises name the solver
// and the problem.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "columba/run.hpp"
#include "framework_test_support.hpp"
#include "probe_solvers.hpp"

namespace columba {
namespace {

using test::FunctionProblem;
using test_plugins::FarCorner;
using test_plugins::RandomSearch;
using ::testing::HasSubstr;

RandomSearch random_search(std::int64_t batch, std::int64_t iterations) {
  return RandomSearch(RandomSearch::options().resolve(
      {{"batch", batch}, {"iterations", iterations}}, "solver 'random_search'"));
}

Result run(const Problem& problem, Solver& solver, const Budget& budget,
           std::vector<Observer*> observers = {}, ThreadPool* pool = nullptr) {
  RunSettings settings;
  settings.seed = 11;
  settings.budget = budget;
  settings.pool = pool;
  settings.observers = std::move(observers);
  return run_solver(problem, solver, {}, settings);
}

const FunctionProblem& sphere3() {
  static const FunctionProblem problem("sphere3", 3, test::sum_of_squares);
  return problem;
}

TEST(Context, WithoutABudgetTheSolverRunsItsOwnCourse) {
  RandomSearch solver = random_search(10, 4);
  const Result result = run(sphere3(), solver, {});
  EXPECT_EQ(result.stop_reason, StopReason::finished);
  EXPECT_EQ(result.iterations, 4);
  EXPECT_EQ(result.evaluations, 40);
  ASSERT_EQ(result.trace.size(), 4u);
  for (std::size_t t = 0; t < result.trace.size(); ++t) {
    EXPECT_EQ(result.trace[t].iteration, static_cast<std::int64_t>(t) + 1);
    EXPECT_EQ(result.trace[t].evaluations, 10 * (static_cast<std::int64_t>(t) + 1));
    EXPECT_EQ(result.trace[t].population, 10);
    if (t > 0) {
      EXPECT_LE(result.trace[t].best_cost, result.trace[t - 1].best_cost);
    }
  }
  EXPECT_EQ(result.trace.back().best_cost, result.best_cost);
  EXPECT_EQ(result.best_cost, result.best_x.squaredNorm());
  EXPECT_TRUE(sphere3().bounds().contains(result.best_x));
}

TEST(Context, EvaluationBudgetStopsTheRunExactly) {
  RandomSearch solver = random_search(10, 1000);
  Budget budget;
  budget.evaluations = 95;
  const Result result = run(sphere3(), solver, budget);
  EXPECT_EQ(result.stop_reason, StopReason::evaluations);
  EXPECT_EQ(result.evaluations, 95);
  EXPECT_EQ(result.iterations, 10);  // the tenth batch was cut to 5 points
}

TEST(Context, IterationBudgetStopsTheRun) {
  RandomSearch solver = random_search(10, 1000);
  Budget budget;
  budget.iterations = 7;
  const Result result = run(sphere3(), solver, budget);
  EXPECT_EQ(result.stop_reason, StopReason::iterations);
  EXPECT_EQ(result.iterations, 7);
  EXPECT_EQ(result.evaluations, 70);
  EXPECT_EQ(result.trace.size(), 7u);
}

TEST(Context, SecondsBudgetStopsTheRun) {
  RandomSearch solver = random_search(10, std::int64_t{1} << 40);
  Budget budget;
  budget.seconds = 0.05;
  const Result result = run(sphere3(), solver, budget);
  EXPECT_EQ(result.stop_reason, StopReason::seconds);
  EXPECT_GE(result.seconds, 0.05);
  EXPECT_LT(result.seconds, 1.0);
  EXPECT_GT(result.iterations, 0);
}

TEST(Context, TargetStopsTheRunAtTheFirstIterationThatReachesIt) {
  RandomSearch solver = random_search(10, 100000);
  Budget budget;
  budget.target = 0.05;
  const Result result = run(sphere3(), solver, budget);
  EXPECT_EQ(result.stop_reason, StopReason::target);
  EXPECT_LE(result.best_cost, 0.05);
  ASSERT_GE(result.trace.size(), 2u);
  EXPECT_GT(result.trace[result.trace.size() - 2].best_cost, 0.05);
}

// Counts what it is told and asks to stop after `stop_after` iterations.
class CountingObserver final : public Observer {
 public:
  explicit CountingObserver(std::int64_t stop_after) : stop_after_(stop_after) {}
  void on_start(const Problem& problem, const std::string& solver) override {
    started = problem.name() + "/" + solver;
  }
  bool on_iteration(const TraceRow& row) override {
    rows.push_back(row);
    return row.iteration < stop_after_;
  }
  void on_finish(const Result& result) override { finished_with = result.stop_reason; }

  std::string started;
  std::vector<TraceRow> rows;
  std::optional<StopReason> finished_with;

 private:
  std::int64_t stop_after_;
};

TEST(Context, AnObserverStopsTheRunAndIsToldEverything) {
  RandomSearch solver = random_search(5, 1000);
  CountingObserver stopper(3), watcher(1000);
  const Result result = run(sphere3(), solver, {}, {&watcher, &stopper});
  EXPECT_EQ(result.stop_reason, StopReason::observer);
  EXPECT_EQ(result.iterations, 3);
  for (const CountingObserver* o : {&stopper, &watcher}) {
    EXPECT_EQ(o->started, "sphere3/random_search");
    ASSERT_EQ(o->rows.size(), 3u);
    EXPECT_EQ(o->rows.back().evaluations, 15);
    EXPECT_EQ(o->finished_with, StopReason::observer);
  }
}

TEST(Context, ABudgetThatRanOutWinsOverTheSolversOwnReason) {
  FarCorner solver{Options()};
  Budget budget;
  budget.evaluations = 1;
  RunSettings settings;
  settings.budget = budget;
  const Result spent = run_solver(sphere3(), solver, {Vector::Zero(3)}, settings);
  EXPECT_EQ(spent.stop_reason, StopReason::evaluations);
  const Result free = run_solver(sphere3(), solver, {Vector::Zero(3)}, RunSettings{});
  EXPECT_EQ(free.stop_reason, StopReason::converged);
  EXPECT_DOUBLE_EQ(free.best_cost, 3.0);
}

TEST(Context, SameSeedSameRunForAnyThreadCount) {
  const FunctionProblem problem(
      "wavy", 8, [](ConstVectorRef x) { return (x.array() * 5.0).cos().sum() + x.squaredNorm(); });
  RandomSearch solver = random_search(64, 20);
  ThreadPool two(2);
  const Result a = run(problem, solver, {}, {}, nullptr);
  const Result b = run(problem, solver, {}, {}, &two);
  EXPECT_EQ(a.best_x, b.best_x);
  EXPECT_EQ(a.best_cost, b.best_cost);
  ASSERT_EQ(a.trace.size(), b.trace.size());
  for (std::size_t t = 0; t < a.trace.size(); ++t)
    EXPECT_EQ(a.trace[t].best_cost, b.trace[t].best_cost);
}

TEST(RunSolver, ALocalMethodWithoutAStartIsAUsageError) {
  FarCorner solver{Options()};
  const Error e = test::expect_error([&] { run_solver(sphere3(), solver, {}, RunSettings{}); });
  EXPECT_TRUE(e.is_usage());
  EXPECT_THAT(e.what(), HasSubstr("solver 'far_corner' is a local method and needs a start point"));
}

TEST(RunSolver, AStartOfTheWrongDimensionIsAUsageErrorNamingBoth) {
  FarCorner solver{Options()};
  const Error e =
      test::expect_error([&] { run_solver(sphere3(), solver, {Vector::Zero(2)}, RunSettings{}); });
  EXPECT_TRUE(e.is_usage());
  EXPECT_THAT(e.what(),
              HasSubstr("solver 'far_corner' has 2 entries; problem 'sphere3' has dimension 3"));
}

// Needs a gradient and a least-squares form, which FunctionProblem does not offer.
class Demanding final : public Solver {
 public:
  std::string name() const override { return "gauss_newton"; }
  Requirements requirements() const override {
    Requirements needs;
    needs.gradient = true;
    needs.least_squares = true;
    return needs;
  }
  Result solve(const Problem&, const std::vector<Vector>&, Context& context) override {
    return context.finish(StopReason::finished);
  }
};

TEST(RunSolver, MissingCapabilitiesAreNamedBeforeTheRun) {
  Demanding solver;
  const Error e = test::expect_error([&] { run_solver(sphere3(), solver, {}, RunSettings{}); });
  EXPECT_TRUE(e.is_usage());
  EXPECT_STREQ(e.what(),
               "solver 'gauss_newton' needs a gradient and a least-squares form (residuals), which "
               "problem 'sphere3' does not provide");
}

TEST(RunSolver, AFailingProblemStopsTheRunWithAnErrorNamingSolverAndProblem) {
  const FunctionProblem problem("fragile", 2, [](ConstVectorRef x) -> double {
    if (x(0) > 0.9) throw std::runtime_error("lookup failed");
    return x.squaredNorm();
  });
  RandomSearch solver = random_search(10, 1000);
  const Error e = test::expect_error([&] { run(problem, solver, {}); });
  EXPECT_FALSE(e.is_usage());
  EXPECT_THAT(e.what(), HasSubstr("solver 'random_search' on problem 'fragile'"));
  EXPECT_THAT(e.what(), HasSubstr("lookup failed"));
}

// Evaluates one point outside the bounds, so the evaluator never has a best point.
class Outside final : public Solver {
 public:
  std::string name() const override { return "outside"; }
  Result solve(const Problem& problem, const std::vector<Vector>&, Context& context) override {
    context.evaluator().evaluate(ConstVectorRef(Vector::Constant(problem.dimension(), 5.0)));
    return context.finish(StopReason::finished);
  }
};

TEST(RunSolver, ARunThatFindsNoPointInsideTheBoundsIsAnError) {
  Outside solver;
  const Error e = test::expect_error([&] { run_solver(sphere3(), solver, {}, RunSettings{}); });
  EXPECT_THAT(e.what(),
              HasSubstr("solver 'outside' found no point inside the bounds of problem 'sphere3' "
                        "(1 evaluations)"));
}

}  // namespace
}  // namespace columba
