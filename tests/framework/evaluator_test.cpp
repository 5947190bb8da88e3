// The evaluator: counting, the evaluation budget inside a batch, NaN/inf checks and exceptions
// with messages naming the problem and the point, best-point tracking, and identical results for
// every thread count.

#include "columba/evaluator.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <limits>
#include <stdexcept>
#include <thread>

#include "columba/random.hpp"
#include "framework_test_support.hpp"

namespace columba {
namespace {

using test::evaluate_one;
using test::FunctionProblem;
using ::testing::HasSubstr;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Population random_population(Eigen::Index dimension, Eigen::Index count, std::uint64_t seed) {
  Random random(seed);
  Population p(dimension, count);
  for (Eigen::Index j = 0; j < count; ++j)
    for (Eigen::Index i = 0; i < dimension; ++i) p(i, j) = random.uniform(-1.0, 1.0);
  return p;
}

Budget evaluations(std::int64_t n) {
  Budget b;
  b.evaluations = n;
  return b;
}

TEST(Evaluator, CountsEveryKindOfEvaluation) {
  FunctionProblem problem("quad", 3, test::sum_of_squares);
  Evaluator evaluator(problem, {}, nullptr);
  EXPECT_EQ(evaluator.evaluations(), 0);
  const Vector x = Vector::Constant(3, 0.5);
  EXPECT_DOUBLE_EQ(evaluator.evaluate(x), 0.75);
  EXPECT_EQ(evaluator.evaluations(), 1);
  const Vector costs = evaluator.evaluate(random_population(3, 8, 1));
  EXPECT_EQ(costs.size(), 8);
  EXPECT_EQ(evaluator.evaluations(), 9);
  EXPECT_EQ(problem.calls(), 9);
  EXPECT_FALSE(evaluator.exhausted());
  EXPECT_GT(evaluator.remaining(), std::int64_t{1} << 40);  // "a large number when unlimited"
}

TEST(Evaluator, BatchBeyondTheBudgetEvaluatesOnlyWhatIsLeftAndGivesInfinityToTheRest) {
  FunctionProblem problem("quad", 2, test::sum_of_squares);
  ThreadPool pool(2);
  Evaluator evaluator(problem, evaluations(5), &pool);
  const Population population = random_population(2, 8, 2);
  const Vector costs = evaluator.evaluate(population);
  for (Eigen::Index j = 0; j < 5; ++j) EXPECT_DOUBLE_EQ(costs[j], population.col(j).squaredNorm());
  for (Eigen::Index j = 5; j < 8; ++j) EXPECT_EQ(costs[j], kInf);
  EXPECT_EQ(problem.calls(), 5);
  EXPECT_EQ(evaluator.evaluations(), 5);
  EXPECT_EQ(evaluator.remaining(), 0);
  EXPECT_TRUE(evaluator.exhausted());
  EXPECT_TRUE(evaluator.evaluations_spent());
  EXPECT_FALSE(evaluator.time_up());
  EXPECT_FALSE(evaluator.target_reached());
  // Nothing more is evaluated once the budget is spent.
  EXPECT_EQ(evaluate_one(evaluator, Vector::Zero(2)), kInf);
  EXPECT_TRUE((evaluator.evaluate(population).array() == kInf).all());
  EXPECT_EQ(problem.calls(), 5);
  EXPECT_EQ(evaluator.evaluations(), 5);
}

// A batch is gated by the time budget column by column: once the time is up the rest are +inf,
// uncounted and never the best; a run's very first evaluation runs however late it comes.
TEST(Evaluator, BatchStopsEvaluatingOnceTheTimeIsUp) {
  FunctionProblem problem("slow", 2, [](ConstVectorRef x) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    return x.squaredNorm();
  });
  Budget budget;
  budget.seconds = 0.1;
  for (const bool threaded : {false, true}) {
    ThreadPool pool(2);
    Evaluator evaluator(problem, budget, threaded ? &pool : nullptr);
    const Vector costs = evaluator.evaluate(random_population(2, 200, 3));
    const auto evaluated = (costs.array() < kInf).count();
    EXPECT_GE(evaluated, 1);
    EXPECT_LT(evaluated, 200);
    EXPECT_EQ(evaluator.evaluations(), evaluated);
    EXPECT_TRUE(evaluator.time_up());
  }
  Budget none;
  none.seconds = 0.0;
  Evaluator late(problem, none, nullptr);
  const Vector costs = late.evaluate(random_population(2, 40, 4));
  EXPECT_LT(costs[0], kInf);
  EXPECT_TRUE((costs.tail(39).array() == kInf).all());
  EXPECT_EQ(late.evaluations(), 1);
}

// Sphere with its gradient and least-squares form; `broken_gradient` makes the gradient NaN.
class SmoothProblem final : public Problem {
 public:
  explicit SmoothProblem(bool broken_gradient = false)
      : bounds_{Vector::Constant(2, -1.0), Vector::Constant(2, 1.0)}, broken_(broken_gradient) {}
  std::string name() const override { return "smooth"; }
  const Bounds& bounds() const override { return bounds_; }
  double evaluate(ConstVectorRef x) const override { return x.squaredNorm(); }
  bool has_gradient() const override { return true; }
  double evaluate_with_gradient(ConstVectorRef x, VectorRef gradient) const override {
    gradient = broken_ ? Vector::Constant(2, kNaN) : Vector(2.0 * x);
    return x.squaredNorm();
  }
  bool has_least_squares() const override { return true; }
  Eigen::Index residual_count() const override { return 2; }
  void residuals(ConstVectorRef x, VectorRef r, double* /*jacobian*/) const override { r = x; }

 private:
  Bounds bounds_;
  bool broken_;
};

TEST(Evaluator, GradientAndResidualCallsCountOnceEach) {
  SmoothProblem problem;
  Evaluator evaluator(problem, evaluations(2), nullptr);
  Vector gradient(2), r(2);
  EXPECT_DOUBLE_EQ(evaluator.evaluate_with_gradient(Vector::Constant(2, 0.5), gradient), 0.5);
  EXPECT_EQ(gradient, Vector::Constant(2, 1.0));
  EXPECT_EQ(evaluator.best_x(), Vector::Constant(2, 0.5));
  EXPECT_EQ(evaluator.evaluations(), 1);
  EXPECT_TRUE(evaluator.residuals(Vector::Constant(2, 0.25), r, nullptr));
  EXPECT_EQ(r, Vector::Constant(2, 0.25));
  EXPECT_EQ(evaluator.evaluations(), 2);
  EXPECT_EQ(evaluator.best_x(), Vector::Constant(2, 0.5));  // residual calls never set the best
  // With the budget spent, a gradient call evaluates nothing.
  EXPECT_EQ(evaluator.evaluate_with_gradient(Vector::Zero(2), gradient), kInf);
  EXPECT_EQ(gradient, Vector::Zero(2));
  EXPECT_EQ(evaluator.evaluations(), 2);
  // ... and neither does a residual call, which says so instead of returning residuals.
  EXPECT_FALSE(evaluator.residuals(Vector::Constant(2, 0.75), r, nullptr));
  EXPECT_EQ(r, Vector::Constant(2, 0.25));
  EXPECT_EQ(evaluator.evaluations(), 2);
}

TEST(Evaluator, NonFiniteGradientIsAnErrorNamingTheProblem) {
  SmoothProblem problem(true);
  Evaluator evaluator(problem, {}, nullptr);
  Vector gradient(2);
  const Error e = test::expect_error(
      [&] { evaluator.evaluate_with_gradient(Vector::Constant(2, 0.5), gradient); });
  EXPECT_THAT(e.what(),
              HasSubstr("problem 'smooth' returned a non-finite gradient at x = [0.5, 0.5]"));
}

TEST(Evaluator, NanCostIsAnErrorNamingTheProblemAndThePoint) {
  FunctionProblem problem("nan_problem", 2, [](ConstVectorRef) { return kNaN; });
  Evaluator evaluator(problem, {}, nullptr);
  Vector x(2);
  x << 0.5, -0.25;
  const Error e = test::expect_error([&] { evaluate_one(evaluator, x); });
  EXPECT_FALSE(e.is_usage());
  EXPECT_THAT(e.what(), HasSubstr("problem 'nan_problem'"));
  EXPECT_THAT(e.what(), HasSubstr("NaN"));
  EXPECT_THAT(e.what(), HasSubstr("[0.5, -0.25]"));
}

TEST(Evaluator, InfiniteCostIsAnErrorUnlessTheProblemDeclaresIt) {
  FunctionProblem undeclared("walls", 1, [](ConstVectorRef) { return kInf; });
  Evaluator strict(undeclared, {}, nullptr);
  const Error e = test::expect_error([&] { evaluate_one(strict, Vector::Constant(1, 0.125)); });
  EXPECT_THAT(e.what(), HasSubstr("problem 'walls' returned an infinite cost at x = [0.125]"));
  EXPECT_THAT(e.what(), HasSubstr("may_return_infinity()"));

  FunctionProblem declared(
      "walls", 1, [](ConstVectorRef) { return kInf; }, -1.0, 1.0, true);
  Evaluator lenient(declared, {}, nullptr);
  EXPECT_EQ(evaluate_one(lenient, Vector::Constant(1, 0.125)), kInf);
  EXPECT_EQ(lenient.evaluations(), 1);
  // A run that only ever sees +inf still has a point to report; any finite cost replaces it.
  ASSERT_EQ(lenient.best_x().size(), 1);
  EXPECT_EQ(lenient.best_x()(0), 0.125);
  EXPECT_EQ(lenient.best_cost(), kInf);
  FunctionProblem plateau(
      "plateau", 1, [](ConstVectorRef x) { return x(0) > 0 ? kInf : 1.0; }, -1.0, 1.0, true);
  Evaluator mixed(plateau, {}, nullptr);
  evaluate_one(mixed, Vector::Constant(1, 0.5));
  evaluate_one(mixed, Vector::Constant(1, -0.5));
  EXPECT_EQ(mixed.best_cost(), 1.0);
  EXPECT_EQ(mixed.best_x()(0), -0.5);
}

TEST(Evaluator, MinusInfinityAndNanStayErrorsEvenWhenInfinityIsDeclared) {
  FunctionProblem minus(
      "pit", 1, [](ConstVectorRef) { return -kInf; }, -1.0, 1.0, true);
  Evaluator evaluator(minus, {}, nullptr);
  EXPECT_THAT(test::expect_error([&] { evaluate_one(evaluator, Vector::Zero(1)); }).what(),
              HasSubstr("problem 'pit' returned an infinite cost"));
  FunctionProblem nan(
      "pit", 1, [](ConstVectorRef) { return kNaN; }, -1.0, 1.0, true);
  Evaluator nan_evaluator(nan, {}, nullptr);
  EXPECT_THAT(test::expect_error([&] { evaluate_one(nan_evaluator, Vector::Zero(1)); }).what(),
              HasSubstr("NaN"));
}

TEST(Evaluator, NanInABatchNamesTheFirstBadColumnWhateverTheThreads) {
  // Columns whose first coordinate is exactly 0.75 or 0.5 return NaN; the error must name the
  // lower-numbered one (column 3) for any thread count.
  FunctionProblem problem("holes", 2, [](ConstVectorRef x) {
    return x(0) == 0.75 || x(0) == 0.5 ? kNaN : x.squaredNorm();
  });
  Population population = Population::Zero(2, 64);
  population(0, 3) = 0.5;
  population(0, 40) = 0.75;
  for (const int threads : {1, 2, 3}) {
    ThreadPool pool(threads);
    Evaluator evaluator(problem, {}, &pool);
    const Error e = test::expect_error([&] { evaluator.evaluate(population); });
    EXPECT_THAT(e.what(), HasSubstr("x = [0.5, 0]")) << threads << " threads";
  }
}

TEST(Evaluator, ExceptionFromTheProblemBecomesAnErrorNamingItAndThePoint) {
  FunctionProblem problem("fragile", 2, [](ConstVectorRef) -> double {
    throw std::runtime_error("table lookup out of range");
  });
  ThreadPool pool(2);
  Evaluator evaluator(problem, {}, &pool);
  const Error single =
      test::expect_error([&] { evaluate_one(evaluator, Vector::Constant(2, 0.5)); });
  EXPECT_THAT(single.what(), HasSubstr("problem 'fragile' failed at x = [0.5, 0.5]"));
  EXPECT_THAT(single.what(), HasSubstr("table lookup out of range"));
  const Error batch = test::expect_error([&] { evaluator.evaluate(random_population(2, 10, 3)); });
  EXPECT_THAT(batch.what(), HasSubstr("problem 'fragile' failed at x = ["));
}

TEST(Evaluator, BestIgnoresPointsOutsideTheBounds) {
  FunctionProblem problem("shifted", 1,
                          [](ConstVectorRef x) { return (x(0) - 3.0) * (x(0) - 3.0); });
  Evaluator evaluator(problem, {}, nullptr);
  EXPECT_EQ(evaluator.best_x().size(), 0);
  EXPECT_EQ(evaluator.best_cost(), kInf);
  evaluate_one(evaluator, Vector::Constant(1, 3.0));  // the optimum, outside [-1, 1]
  EXPECT_EQ(evaluator.best_x().size(), 0);
  EXPECT_EQ(evaluator.best_cost(), kInf);
  evaluate_one(evaluator, Vector::Constant(1, 0.5));
  EXPECT_DOUBLE_EQ(evaluator.best_cost(), 6.25);
  evaluate_one(evaluator, Vector::Constant(1, 1.0));  // on the bound: inside
  EXPECT_DOUBLE_EQ(evaluator.best_cost(), 4.0);
  EXPECT_EQ(evaluator.best_x()(0), 1.0);
  evaluate_one(evaluator, Vector::Constant(1, 1.0 + 1e-12));
  EXPECT_EQ(evaluator.best_x()(0), 1.0);
  evaluate_one(evaluator, Vector::Constant(1, -0.5));  // worse: the best stays
  EXPECT_EQ(evaluator.best_x()(0), 1.0);
}

TEST(Evaluator, TiesInABatchKeepTheEarlierColumn) {
  FunctionProblem problem("abs", 1, [](ConstVectorRef x) { return std::abs(x(0)); });
  ThreadPool pool(2);
  Evaluator evaluator(problem, {}, &pool);
  Population population(1, 4);
  population << 0.9, -0.25, 0.25, 0.5;
  evaluator.evaluate(population);
  EXPECT_EQ(evaluator.best_x()(0), -0.25);
}

TEST(Evaluator, ResultsAreIdenticalForOneAndTwoThreads) {
  FunctionProblem problem("wavy", 30, [](ConstVectorRef x) {
    return (x.array() * 3.0).sin().square().sum() + x.squaredNorm();
  });
  const Population population = random_population(30, 1500, 4);
  Evaluator inline_evaluator(problem, {}, nullptr);
  ThreadPool one(1), two(2);
  Evaluator single(problem, {}, &one), dual(problem, {}, &two);
  const Vector a = inline_evaluator.evaluate(population);
  const Vector b = single.evaluate(population);
  const Vector c = dual.evaluate(population);
  EXPECT_TRUE((a.array() == b.array()).all());
  EXPECT_TRUE((a.array() == c.array()).all());
  EXPECT_EQ(inline_evaluator.best_x(), dual.best_x());
  EXPECT_EQ(inline_evaluator.best_cost(), dual.best_cost());
  EXPECT_EQ(single.evaluations(), dual.evaluations());
}

TEST(Evaluator, TargetIsReachedOnceACostAtOrBelowItIsFound) {
  FunctionProblem problem("quad", 1, test::sum_of_squares);
  Budget budget;
  budget.target = 0.25;
  Evaluator evaluator(problem, budget, nullptr);
  evaluate_one(evaluator, Vector::Constant(1, 0.75));
  EXPECT_FALSE(evaluator.target_reached());
  evaluate_one(evaluator, Vector::Constant(1, 0.5));  // exactly the target
  EXPECT_TRUE(evaluator.target_reached());
  EXPECT_TRUE(evaluator.exhausted());
}

TEST(Evaluator, TimeIsUpAfterTheSecondsBudget) {
  FunctionProblem problem("quad", 1, test::sum_of_squares);
  Budget budget;
  budget.seconds = 0.02;
  Evaluator evaluator(problem, budget, nullptr);
  EXPECT_FALSE(evaluator.time_up());
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  EXPECT_TRUE(evaluator.time_up());
  EXPECT_TRUE(evaluator.exhausted());
  EXPECT_GE(evaluator.elapsed_seconds(), 0.02);
}

}  // namespace
}  // namespace columba
