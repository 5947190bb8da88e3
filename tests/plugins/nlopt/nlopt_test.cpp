#include <gtest/gtest.h>

#include <algorithm>
#include <ostream>
#include <string>
#include <vector>

#include "columba/error.hpp"
#include "refiner_problems.hpp"
#include "test_support.hpp"

namespace columba::test {
namespace {

const std::vector<std::string> kAlgorithms = {"LN_BOBYQA",
                                              "LN_NEWUOA_BOUND",
                                              "LN_COBYLA",
                                              "LN_NELDERMEAD",
                                              "LN_SBPLX",
                                              "LN_PRAXIS",
                                              "LD_LBFGS",
                                              "LD_VAR1",
                                              "LD_VAR2",
                                              "LD_TNEWTON",
                                              "LD_TNEWTON_RESTART",
                                              "LD_TNEWTON_PRECOND",
                                              "LD_TNEWTON_PRECOND_RESTART",
                                              "LD_MMA",
                                              "LD_CCSAQ",
                                              "LD_SLSQP",
                                              "AUGLAG+LD_LBFGS",
                                              "AUGLAG+LD_TNEWTON_PRECOND_RESTART",
                                              "AUGLAG+LN_BOBYQA",
                                              "AUGLAG+LN_SBPLX"};
// Global methods are listed too, but start cold and are tested on their own.
const std::vector<std::string> kGlobalAlgorithms = {"GN_ISRES"};

bool is_gradient_based(const std::string& algorithm) {
  return algorithm.find("LD_") != std::string::npos;
}

std::shared_ptr<Problem> rosenbrock(int dim) {
  return bundled_registry().make_problem("rosenbrock", {{"dim", dim}});
}

Vector classic_start(int dim) {
  Vector x(dim);
  for (int i = 0; i < dim; ++i) x[i] = i % 2 == 0 ? -1.2 : 1.0;
  return x;
}

TEST(NloptPlugin, ListsEveryLocalAlgorithmWithASummaryAndItsFamilyOptions) {
  const Registry& registry = bundled_registry();
  std::vector<std::string> listed;
  for (const ComponentInfo& info : registry.components())
    if (info.name.starts_with("nlopt:")) listed.push_back(info.name.substr(6));
  std::vector<std::string> expected = kAlgorithms;
  expected.insert(expected.end(), kGlobalAlgorithms.begin(), kGlobalAlgorithms.end());
  std::sort(expected.begin(), expected.end());
  std::sort(listed.begin(), listed.end());
  EXPECT_EQ(listed, expected);
  for (const std::string& algorithm : kAlgorithms) {
    const ComponentInfo& info = registry.find(ComponentKind::solver, "nlopt:" + algorithm);
    EXPECT_GT(info.summary.size(), 20u) << algorithm;
    EXPECT_NE(info.summary.find('\n'), 0u) << algorithm;
    EXPECT_EQ(info.options.find("gradient") != nullptr, is_gradient_based(algorithm)) << algorithm;
    EXPECT_EQ(info.options.find("initial_step") != nullptr, !is_gradient_based(algorithm))
        << algorithm;
  }
}

TEST(NloptPlugin, RefusesAnOptionItsFamilyWouldIgnore) {
  const std::string message = error_message(
      [] {
        (void)bundled_registry().make_solver("nlopt:LN_BOBYQA", {{"gradient", "central"}});
      },
      Error::Kind::usage);
  EXPECT_NE(message.find("gradient"), std::string::npos) << message;
}

class EveryAlgorithm : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryAlgorithm, ReachesTheRosenbrockOptimumFromTheClassicStart) {
  const auto problem = rosenbrock(2);
  const Result result = refine("nlopt:" + GetParam(), {{"xtol_rel", 1e-12}, {"ftol_rel", 1e-15}},
                               *problem, classic_start(2), evaluation_budget(40000));
  EXPECT_LT(result.best_cost, 1e-6) << to_string(result.stop_reason);
  EXPECT_NEAR(result.best_x[0], 1.0, 1e-2);
  EXPECT_NEAR(result.best_x[1], 1.0, 2e-2);
  EXPECT_LE(result.evaluations, 40000);
}

TEST_P(EveryAlgorithm, EndsOnTheBoundWhenTheOptimumLiesOutsideANarrowedBox) {
  // The optimum (3, 3, 3) is outside [-1, 1]^3: the constrained optimum is the corner (1, 1, 1).
  // No point outside the box is ever evaluated, also not by finite differences.
  const ShiftedSphere problem(Vector::Constant(3, 3.0), -1.0, 1.0, {.gradient = false});
  const Result result = refine("nlopt:" + GetParam(), nlohmann::json::object(), problem,
                               Vector::Constant(3, 5.0), evaluation_budget(20000));
  EXPECT_NEAR(result.best_cost, 12.0, 1e-4);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(result.best_x[i], 1.0, 1e-4) << i;
  EXPECT_TRUE(problem.bounds().contains(result.best_x));
  EXPECT_EQ(problem.outside(), 0) << "start (5, 5, 5) must be clamped into the box";
}

INSTANTIATE_TEST_SUITE_P(NloptPlugin, EveryAlgorithm, ::testing::ValuesIn(kAlgorithms));

TEST(NloptPlugin, AnalyticGradientOnAProblemWithoutOneIsRefusedBeforeAnyEvaluation) {
  const ShiftedSphere problem(Vector::Constant(4, 1.0), -5.0, 5.0, {.gradient = false});
  try {
    (void)refine("nlopt:LD_LBFGS", {{"gradient", "analytic"}}, problem, Vector::Zero(4));
    FAIL() << "expected a usage error";
  } catch (const Error& e) {
    EXPECT_TRUE(e.is_usage());
    const std::string message = e.what();
    EXPECT_NE(message.find("shifted_sphere"), std::string::npos) << message;
    EXPECT_NE(message.find("gradient"), std::string::npos) << message;
  }
  EXPECT_EQ(problem.evaluations(), 0);
}

TEST(NloptPlugin, FiniteDifferencesStandInForAMissingGradientAndAreCounted) {
  for (const std::string scheme : {"auto", "central", "forward"}) {
    const ShiftedSphere problem(Vector::LinSpaced(4, -1.0, 2.0), -5.0, 5.0, {.gradient = false});
    const Result result =
        refine("nlopt:LD_LBFGS", {{"gradient", scheme}}, problem, Vector::Constant(4, 4.0));
    EXPECT_LT(result.best_cost, 1e-8) << scheme;
    // One NLopt call costs 1 + D (forward) or 1 + 2D (central) evaluations, all counted.
    EXPECT_EQ(result.evaluations, problem.evaluations()) << scheme;
    EXPECT_GE(result.evaluations, scheme == "forward" ? 10 : 18) << scheme;
  }
}

TEST(NloptPlugin, AutoGradientUsesTheAnalyticOneWhenThereIsOne) {
  const ShiftedSphere problem(Vector::LinSpaced(4, -1.0, 2.0), -5.0, 5.0);
  const Result result =
      refine("nlopt:LD_LBFGS", nlohmann::json::object(), problem, Vector::Constant(4, 4.0));
  EXPECT_LT(result.best_cost, 1e-12);
  EXPECT_LT(result.evaluations, 10) << "analytic gradients cost one evaluation per call";
}

TEST(NloptPlugin, HonoursTheEvaluationBudgetExactlyEvenWithDifferences) {
  const auto problem = rosenbrock(10);
  for (const auto& [solver, options] : std::vector<std::pair<std::string, nlohmann::json>>{
           {"nlopt:LN_BOBYQA", nlohmann::json::object()},
           {"nlopt:LD_LBFGS", {{"gradient", "central"}}},
           {"nlopt:LD_MMA", {{"gradient", "forward"}}}}) {
    const Result result =
        refine(solver, options, *problem, classic_start(10), evaluation_budget(100));
    EXPECT_LE(result.evaluations, 100) << solver;
    EXPECT_GE(result.evaluations, 90) << solver;
    EXPECT_EQ(result.stop_reason, StopReason::evaluations) << solver;
  }
}

TEST(NloptPlugin, StopsAtTheTargetCost) {
  const auto problem = rosenbrock(4);
  Budget budget;
  budget.target = 1e-2;
  const Result result =
      refine("nlopt:LN_BOBYQA", nlohmann::json::object(), *problem, classic_start(4), budget);
  EXPECT_EQ(result.stop_reason, StopReason::target);
  EXPECT_LE(result.best_cost, 1e-2);
}

TEST(NloptPlugin, TraceHasARowPerPercentOfImprovementAndEndsOnTheBest) {
  const auto problem = rosenbrock(4);
  const Result result = refine("nlopt:LN_BOBYQA", nlohmann::json::object(), *problem,
                               classic_start(4), evaluation_budget(2000));
  const auto& trace = result.trace;
  ASSERT_GE(trace.size(), 3u);
  EXPECT_LT(trace.size(), static_cast<std::size_t>(result.evaluations) / 2);
  EXPECT_EQ(result.iterations, static_cast<std::int64_t>(trace.size()));
  for (std::size_t i = 1; i + 1 < trace.size(); ++i) {
    EXPECT_LE(trace[i].best_cost, 0.99 * trace[i - 1].best_cost) << i;
    EXPECT_GT(trace[i].evaluations, trace[i - 1].evaluations) << i;
  }
  EXPECT_LT(trace.back().best_cost, trace[trace.size() - 2].best_cost);
  EXPECT_EQ(trace.back().best_cost, result.best_cost);
}

struct FaultCase {
  std::string solver;
  nlohmann::json options;
  Fault fault;
  const char* expected;
};

void PrintTo(const FaultCase& c, std::ostream* out) {
  *out << c.solver << " " << c.options.dump() << (c.fault == Fault::nan ? " NaN" : " exception");
}

class ObjectiveFaults : public ::testing::TestWithParam<FaultCase> {};

TEST_P(ObjectiveFaults, AreReportedAsAnErrorNamingTheProblem) {
  const FaultCase& c = GetParam();
  // One healthy call: the sphere is so easy that LD_LBFGS converges within a handful.
  const FaultyProblem problem(3, c.fault, 1);
  expect_objective_fault(c.solver, c.options, problem, c.expected);
}

INSTANTIATE_TEST_SUITE_P(
    NloptPlugin, ObjectiveFaults,
    ::testing::Values(
        FaultCase{"nlopt:LN_BOBYQA", nlohmann::json::object(), Fault::exception, "sensor offline"},
        FaultCase{"nlopt:LN_BOBYQA", nlohmann::json::object(), Fault::nan, "NaN"},
        FaultCase{"nlopt:LD_LBFGS", {{"gradient", "analytic"}}, Fault::exception, "sensor offline"},
        FaultCase{"nlopt:LD_SLSQP", {{"gradient", "central"}}, Fault::exception, "sensor offline"},
        FaultCase{"nlopt:LD_MMA", {{"gradient", "forward"}}, Fault::nan, "NaN"}));

}  // namespace
}  // namespace columba::test
