// NLopt's constrained methods on a problem with a constrained form and a known optimum:
//
//   min (x0 − 2)² + (x1 − 1)²  s.t.  x0² − x1 <= 0,  x0 + x1 − 2 <= 0,  on [−3, 3]²
//
// Both constraints are active at the optimum (1, 1), f* = 1 (multipliers 2/3 and 2/3 > 0).

#include <gtest/gtest.h>

#include <atomic>

#include "columba/error.hpp"
#include "refiner_problems.hpp"
#include "test_support.hpp"

namespace columba::test {
namespace {

class ConstrainedAlgorithm : public ::testing::TestWithParam<std::string> {};

TEST_P(ConstrainedAlgorithm, ReachesTheConstrainedOptimumAndCountsEachPointOnce) {
  const TwoConstraints problem;
  const Result result = refine("nlopt:" + GetParam(), nlohmann::json::object(), problem,
                               Vector::Zero(2), evaluation_budget(20000));
  EXPECT_NEAR(result.best_x[0], 1.0, 1e-4) << to_string(result.stop_reason);
  EXPECT_NEAR(result.best_x[1], 1.0, 1e-4);
  EXPECT_NEAR(result.best_cost, 1.0, 1e-4);
  Vector g(2);
  problem.evaluate_constrained(result.best_x, g);
  EXPECT_LE(g.maxCoeff(), 0.0) << "the answer passes the exact feasibility test";
  EXPECT_EQ(result.evaluations + 1, problem.calls()) << "f and g at a point: one evaluation";
}

INSTANTIATE_TEST_SUITE_P(NloptPlugin, ConstrainedAlgorithm,
                         ::testing::Values("LD_SLSQP", "LD_MMA", "LD_CCSAQ", "LN_COBYLA",
                                           "AUGLAG+LD_LBFGS", "AUGLAG+LN_BOBYQA"));

TEST(NloptConstraints, ScreeningKeepsOnlyNearRowsAndStillEndsFeasible) {
  // From (0, 0) row 2 is at −2: screened out, it joins once the first answer violates it.
  const TwoConstraints problem;
  const Result result = refine("nlopt:LD_SLSQP", {{"screen", 0.5}}, problem, Vector::Zero(2),
                               evaluation_budget(5000));
  EXPECT_NEAR(result.best_x[0], 1.0, 1e-4);
  EXPECT_NEAR(result.best_x[1], 1.0, 1e-4);
}

TEST(NloptConstraints, PenaltyModeSeesOnlyThePenalisedCost) {
  const TwoConstraints problem;
  (void)refine("nlopt:LN_COBYLA", {{"constraints", "penalty"}}, problem, Vector::Zero(2),
               evaluation_budget(2000));
  EXPECT_EQ(problem.calls(), 0);
}

TEST(NloptConstraints, ExplicitConstraintsOnAProblemWithoutThemAreRefusedBeforeTheRun) {
  const ShiftedSphere problem(Vector::Constant(2, 1.0), -5.0, 5.0);
  const std::string message = error_message(
      [&] {
        (void)refine("nlopt:LD_SLSQP", {{"constraints", "explicit"}}, problem, Vector::Zero(2));
      },
      Error::Kind::usage);
  EXPECT_NE(message.find("constrained form"), std::string::npos) << message;
  EXPECT_NE(message.find("shifted_sphere"), std::string::npos) << message;
  EXPECT_EQ(problem.evaluations(), 0);
}

TEST(NloptConstraints, IsresIsGlobalSeededAndNeedsABudget) {
  const TwoConstraints problem;
  auto isres = bundled_registry().make_solver("nlopt:GN_ISRES", nlohmann::json::object());
  RunSettings settings;
  settings.seed = 7;
  settings.budget = evaluation_budget(20000);
  const Result first = run_solver(problem, *isres, {}, settings);
  const Result again = run_solver(problem, *isres, {}, settings);
  EXPECT_NEAR(first.best_cost, 1.0, 2e-2);
  EXPECT_EQ(first.best_x, again.best_x);
  EXPECT_EQ(first.evaluations, again.evaluations);
  settings.budget = Budget{};
  const std::string message =
      error_message([&] { (void)run_solver(problem, *isres, {}, settings); }, Error::Kind::usage);
  EXPECT_NE(message.find("budget"), std::string::npos) << message;
}

}  // namespace
}  // namespace columba::test
