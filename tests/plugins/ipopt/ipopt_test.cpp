// The ipopt refiner on small problems: its options, the bounds (no point outside them is ever
// evaluated), the budget, the same bits from the same start, the problem's sparse Jacobian used
// when it has one, and faults reported as errors naming the problem.

#include <gtest/gtest.h>

#include <atomic>
#include <string>
#include <thread>
#include <vector>

#include "columba/error.hpp"
#include "refiner_problems.hpp"
#include "test_support.hpp"

namespace columba::test {
namespace {

TEST(IpoptPlugin, DeclaresIpoptsOptionsAndRefusesBadValuesNamingTheKey) {
  const auto& registry = bundled_registry();
  EXPECT_NO_THROW((void)registry.make_solver(
      "ipopt", {{"tol", 1e-6}, {"max_iter", 50}, {"mu_strategy", "adaptive"}}));
  for (const auto& option :
       std::vector<std::pair<std::string, nlohmann::json>>{{"tol", 0.0},
                                                           {"linear_solver", "ma27"},
                                                           {"hessian_approximation", "exact"},
                                                           {"mu_strategy", "probing"},
                                                           {"constraint_margin", -1.0}}) {
    const std::string message = error_message(
        [&] {
          (void)registry.make_solver("ipopt", {{option.first, option.second}});
        },
        Error::Kind::usage);
    EXPECT_NE(message.find(option.first), std::string::npos) << message;
  }
}

TEST(IpoptPlugin, ReachesTheConstrainedOptimumWithTheSparseAndTheDenseJacobian) {
  for (const bool sparse : {true, false}) {
    const TwoConstraints problem(sparse);
    const Result result = refine("ipopt", nlohmann::json::object(), problem, Vector::Zero(2),
                                 evaluation_budget(2000));
    EXPECT_NEAR(result.best_x[0], 1.0, 1e-4) << to_string(result.stop_reason);
    EXPECT_NEAR(result.best_x[1], 1.0, 1e-4);
    EXPECT_NEAR(result.best_cost, 1.0, 1e-4);
    EXPECT_EQ(result.stop_reason, StopReason::converged);
    Vector g(2);
    problem.evaluate_constrained(result.best_x, g);
    EXPECT_LE(g.maxCoeff(), 0.0) << "the answer passes the exact feasibility test";
    // One evaluation per point, through the sparse call (which the defaults route to the dense
    // one when the problem lists no structure of its own).
    EXPECT_EQ(sparse ? problem.sparse_calls() : problem.dense_calls(), result.evaluations);
    EXPECT_EQ(sparse ? problem.dense_calls() : problem.sparse_calls(), 0);
  }
}

TEST(IpoptPlugin, EndsOnTheBoundAndNeverEvaluatesOutsideIt) {
  // The optimum (3, 3, 3) is outside [−1, 1]³: the constrained optimum is the corner (1, 1, 1).
  const ShiftedSphere problem(Vector::Constant(3, 3.0), -1.0, 1.0);
  const Result result = refine("ipopt", nlohmann::json::object(), problem, Vector::Constant(3, 5.0),
                               evaluation_budget(2000));
  EXPECT_NEAR(result.best_cost, 12.0, 1e-5);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(result.best_x[i], 1.0, 1e-6) << i;
  EXPECT_TRUE(problem.bounds().contains(result.best_x));
  EXPECT_EQ(problem.outside(), 0) << "start (5, 5, 5) must be clamped into the box";
}

TEST(IpoptPlugin, HonoursTheEvaluationBudgetAndNamesIt) {
  const auto problem = bundled_registry().make_problem("rosenbrock", {{"dim", 10}});
  const Result result = refine("ipopt", nlohmann::json::object(), *problem,
                               Vector::Constant(10, -1.2), evaluation_budget(25));
  EXPECT_LE(result.evaluations, 25);
  EXPECT_GE(result.evaluations, 20);
  EXPECT_EQ(result.stop_reason, StopReason::evaluations);
}

TEST(IpoptPlugin, HonoursTheIterationBudget) {
  const auto problem = bundled_registry().make_problem("rosenbrock", {{"dim", 10}});
  Budget budget;
  budget.iterations = 5;
  const Result result =
      refine("ipopt", nlohmann::json::object(), *problem, Vector::Constant(10, -1.2), budget);
  EXPECT_LE(result.iterations, 5);
  EXPECT_EQ(result.stop_reason, StopReason::iterations);
}

TEST(IpoptPlugin, TheSameStartGivesTheSameBits) {
  const auto problem = bundled_registry().make_problem("cec2006_g07", nlohmann::json::object());
  const Vector start = 0.5 * (problem->bounds().lower + problem->bounds().upper);
  const Result first = refine("ipopt", nlohmann::json::object(), *problem, start);
  const Result again = refine("ipopt", nlohmann::json::object(), *problem, start);
  EXPECT_EQ(first.best_x, again.best_x);
  EXPECT_EQ(first.best_cost, again.best_cost);
  EXPECT_EQ(first.evaluations, again.evaluations);
  EXPECT_EQ(first.iterations, again.iterations);
}

TEST(IpoptPlugin, SolvesInParallelThreadsGiveTheBitsOfEachAlone) {
  // MUMPS keeps global state: without the plugin's lock two solves at once corrupt the heap.
  const auto problem = bundled_registry().make_problem("uav_path", {{"waypoints", 40}});
  const Vector start =
      problem->canonical_point(0.5 * (problem->bounds().lower + problem->bounds().upper));
  const Result alone = refine("ipopt", {{"max_iter", 40}}, *problem, start);
  std::vector<Result> results(4);
  std::vector<std::thread> threads;
  for (Result& result : results)
    threads.emplace_back([&] { result = refine("ipopt", {{"max_iter", 40}}, *problem, start); });
  for (std::thread& thread : threads) thread.join();
  for (const Result& result : results) {
    EXPECT_EQ(result.best_x, alone.best_x);
    EXPECT_EQ(result.evaluations, alone.evaluations);
  }
}

TEST(IpoptPlugin, NeedsAStartAndDerivatives) {
  const ShiftedSphere plain(Vector::Constant(2, 1.0), -5.0, 5.0, {.gradient = false});
  const std::string message = error_message(
      [&] { (void)refine("ipopt", nlohmann::json::object(), plain, Vector::Zero(2)); },
      Error::Kind::usage);
  EXPECT_NE(message.find("shifted_sphere"), std::string::npos) << message;
  EXPECT_NE(message.find("gradient"), std::string::npos) << message;
  EXPECT_EQ(plain.evaluations(), 0);
  const ShiftedSphere smooth(Vector::Constant(2, 1.0), -5.0, 5.0);
  auto ipopt = bundled_registry().make_solver("ipopt", nlohmann::json::object());
  EXPECT_THROW((void)run_solver(smooth, *ipopt, {}, RunSettings{}), Error);
}

TEST(IpoptPlugin, AFaultInTheProblemIsAnErrorNamingIt) {
  expect_objective_fault("ipopt", nlohmann::json::object(), FaultyProblem(3, Fault::exception, 2),
                         "sensor offline");
  expect_objective_fault("ipopt", nlohmann::json::object(), FaultyProblem(3, Fault::nan, 2), "NaN");
}

}  // namespace
}  // namespace columba::test
