#include <gtest/gtest.h>

#include <ostream>
#include <string>
#include <vector>

#include "columba/error.hpp"
#include "refiner_problems.hpp"
#include "test_support.hpp"

namespace columba::test {
namespace {

const std::vector<std::string> kLeastSquares = {"ceres:lm", "ceres:dogleg"};
const std::vector<std::string> kLineSearch = {"ceres:lbfgs", "ceres:bfgs", "ceres:ncg"};

std::shared_ptr<Problem> rosenbrock(int dim) {
  return bundled_registry().make_problem("rosenbrock", {{"dim", dim}});
}

Vector classic_start(int dim) {
  Vector x(dim);
  for (int i = 0; i < dim; ++i) x[i] = i % 2 == 0 ? -1.2 : 1.0;
  return x;
}

void expect_usage_error_naming(const std::string& solver, const Problem& problem,
                               const std::string& missing) {
  try {
    (void)refine(solver, nlohmann::json::object(), problem, Vector::Zero(problem.dimension()));
    FAIL() << solver << ": expected a usage error";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_TRUE(e.is_usage()) << message;
    EXPECT_NE(message.find(problem.name()), std::string::npos) << message;
    EXPECT_NE(message.find(missing), std::string::npos) << message;
  }
}

TEST(CeresPlugin, ListsTheFiveMethodsWithTheirOptions) {
  const Registry& registry = bundled_registry();
  for (const auto& name : kLeastSquares) {
    const ComponentInfo& info = registry.find(ComponentKind::solver, name);
    EXPECT_NE(info.options.find("linear_solver"), nullptr) << name;
    EXPECT_NE(info.options.find("num_threads"), nullptr) << name;
    EXPECT_EQ(info.options.find("dogleg_type") != nullptr, name == "ceres:dogleg") << name;
  }
  for (const auto& name : kLineSearch) {
    const ComponentInfo& info = registry.find(ComponentKind::solver, name);
    EXPECT_GT(info.summary.size(), 20u) << name;
    EXPECT_EQ(info.options.find("linear_solver"), nullptr) << name;
    EXPECT_NE(info.options.find("max_iterations"), nullptr) << name;
  }
}

TEST(CeresPlugin, RejectsALinearSolverItDoesNotOffer) {
  const std::string message = error_message(
      [] {
        (void)bundled_registry().make_solver("ceres:lm", {{"linear_solver", "dense_schur"}});
      },
      Error::Kind::usage);
  EXPECT_NE(message.find("dense_qr"), std::string::npos) << message;
}

class EveryMethod : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryMethod, ReachesTheRosenbrockOptimumFromTheClassicStart) {
  const auto problem = rosenbrock(6);
  const Result result =
      refine(GetParam(), {{"max_iterations", 2000}, {"function_tolerance", 1e-14}}, *problem,
             classic_start(6));
  EXPECT_LT(result.best_cost, 1e-8) << to_string(result.stop_reason);
  EXPECT_LT((result.best_x.array() - 1.0).abs().maxCoeff(), 1e-3);
  EXPECT_FALSE(result.trace.empty());
}

TEST_P(EveryMethod, KeepsItsResultInsideANarrowedBox) {
  // The optimum (3, 3, 3) is outside [-1, 1]^3; the constrained optimum is the corner (1, 1, 1).
  // Least squares honour the bounds throughout; the line searches are projected at the end.
  const ShiftedSphere problem(Vector::Constant(3, 3.0), -1.0, 1.0);
  const Result result = refine(GetParam(), nlohmann::json::object(), problem, Vector::Zero(3));
  EXPECT_TRUE(problem.bounds().contains(result.best_x));
  EXPECT_NEAR(result.best_cost, 12.0, 1e-6);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(result.best_x[i], 1.0, 1e-6) << i;
}

TEST_P(EveryMethod, HonoursTheEvaluationBudget) {
  const auto problem = rosenbrock(10);
  const Result result = refine(GetParam(), {{"max_iterations", 1000}}, *problem, classic_start(10),
                               evaluation_budget(15));
  EXPECT_LE(result.evaluations, 15);
  EXPECT_EQ(result.stop_reason, StopReason::evaluations);
}

TEST_P(EveryMethod, PrintsNothingUnlessVerbose) {
  const auto problem = rosenbrock(4);
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  (void)refine(GetParam(), nlohmann::json::object(), *problem, classic_start(4));
  const std::string out = ::testing::internal::GetCapturedStdout();
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(out, "");
  EXPECT_EQ(err, "");
}

TEST(CeresPlugin, VerbosePrintsCeresProgressOnStdout) {
  const auto problem = rosenbrock(4);
  ::testing::internal::CaptureStdout();
  (void)refine("ceres:lm", {{"verbose", true}}, *problem, classic_start(4));
  EXPECT_NE(::testing::internal::GetCapturedStdout().find("iter"), std::string::npos);
}

std::vector<std::string> all_methods() {
  std::vector<std::string> all = kLeastSquares;
  all.insert(all.end(), kLineSearch.begin(), kLineSearch.end());
  return all;
}

std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
  return info.param.substr(6);
}

INSTANTIATE_TEST_SUITE_P(CeresPlugin, EveryMethod, ::testing::ValuesIn(all_methods()), test_name);

TEST(CeresPlugin, LineSearchKeepsTheStartWhenTheProjectedResultIsWorse) {
  // f = (x - 3)^2 + 10 (y - x + 2)^2 on [-1, 1]^2 has its free minimum at (3, 1); projected, that
  // is (1, 1) with f = 44, far worse than the start (1, -1) with f = 4.
  class Valley final : public Problem {
   public:
    std::string name() const override { return "valley"; }
    const Bounds& bounds() const override { return bounds_; }
    double evaluate(ConstVectorRef x) const override {
      return std::pow(x[0] - 3.0, 2) + 10.0 * std::pow(x[1] - x[0] + 2.0, 2);
    }
    bool has_gradient() const override { return true; }
    double evaluate_with_gradient(ConstVectorRef x, VectorRef g) const override {
      g[0] = 2.0 * (x[0] - 3.0) - 20.0 * (x[1] - x[0] + 2.0);
      g[1] = 20.0 * (x[1] - x[0] + 2.0);
      return evaluate(x);
    }

   private:
    Bounds bounds_{Vector::Constant(2, -1.0), Vector::Constant(2, 1.0)};
  } valley;
  for (const auto& solver : kLineSearch) {
    const Result result =
        refine(solver, nlohmann::json::object(), valley, (Vector(2) << 1.0, -1.0).finished());
    EXPECT_LE(result.best_cost, 4.0) << solver;
    EXPECT_TRUE(valley.bounds().contains(result.best_x)) << solver;
  }
}

TEST(CeresPlugin, LeastSquaresReportTheTrueCostOfTheirPoint) {
  const auto problem = rosenbrock(6);
  const Result result = refine("ceres:lm", nlohmann::json::object(), *problem, classic_start(6));
  EXPECT_DOUBLE_EQ(result.best_cost, problem->evaluate(result.best_x));
  // Every trace row holds a true cost, evaluated after each successful step.
  ASSERT_GE(result.trace.size(), 2u);
  EXPECT_LT(result.trace.back().best_cost, result.trace.front().best_cost);
}

TEST(CeresPlugin, RefusesAProblemWithoutTheFormAMethodNeeds) {
  const ShiftedSphere no_residuals(Vector::Zero(3), -1.0, 1.0, {.least_squares = false});
  const ShiftedSphere no_gradient(Vector::Zero(3), -1.0, 1.0, {.gradient = false});
  for (const auto& solver : kLeastSquares)
    expect_usage_error_naming(solver, no_residuals, "least-squares");
  for (const auto& solver : kLineSearch) expect_usage_error_naming(solver, no_gradient, "gradient");
  EXPECT_EQ(no_residuals.evaluations(), 0);
  EXPECT_EQ(no_gradient.evaluations(), 0);
}

struct FaultCase {
  std::string solver;
  Fault fault;
  int healthy;
  const char* expected;
};

void PrintTo(const FaultCase& c, std::ostream* out) {
  *out << c.solver << (c.fault == Fault::nan ? " NaN" : " exception") << " after " << c.healthy;
}

class ObjectiveFaults : public ::testing::TestWithParam<FaultCase> {};

TEST_P(ObjectiveFaults, AreReportedAsAnErrorNamingTheProblem) {
  const FaultCase& c = GetParam();
  const FaultyProblem problem(3, c.fault, c.healthy);
  expect_objective_fault(c.solver, nlohmann::json::object(), problem, c.expected);
}

// healthy = 0 fails on the very first call, 2 in the middle of the iterations.
INSTANTIATE_TEST_SUITE_P(
    CeresPlugin, ObjectiveFaults,
    ::testing::Values(FaultCase{"ceres:lm", Fault::exception, 0, "sensor offline"},
                      FaultCase{"ceres:lm", Fault::exception, 2, "sensor offline"},
                      FaultCase{"ceres:dogleg", Fault::nan, 2, "non-finite residuals"},
                      FaultCase{"ceres:lbfgs", Fault::exception, 2, "sensor offline"},
                      FaultCase{"ceres:bfgs", Fault::nan, 0, "NaN"},
                      FaultCase{"ceres:ncg", Fault::nan, 2, "NaN"}));

}  // namespace
}  // namespace columba::test
