// columba/finite_difference.hpp: both schemes against a closed-form gradient inside the box,
// every difference point inside the box at a bound and on a fixed coordinate, one batch of
// 1 + D or 1 + 2D counted evaluations whose results do not depend on the thread pool, the
// default steps, and bad arguments as usage errors.

#include "columba/finite_difference.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <utility>

#include "columba/error.hpp"
#include "columba/thread_pool.hpp"

namespace columba {
namespace {

// f(x) = Σ (i + 1)·x_i² + sin(x_0·x_1) on a box given per coordinate; counts the points it was
// asked for outside the box.
class Smooth final : public Problem {
 public:
  Smooth(Vector lower, Vector upper) : bounds_{std::move(lower), std::move(upper)} {}
  explicit Smooth(Eigen::Index dimension)
      : Smooth(Vector::Constant(dimension, -5.0), Vector::Constant(dimension, 5.0)) {}

  std::string name() const override { return "smooth"; }
  const Bounds& bounds() const override { return bounds_; }
  double evaluate(ConstVectorRef x) const override {
    if (!bounds_.contains(x)) outside_.fetch_add(1);
    double f = std::sin(x[0] * x[1]);
    for (Eigen::Index i = 0; i < x.size(); ++i) f += static_cast<double>(i + 1) * x[i] * x[i];
    return f;
  }
  static Vector gradient(ConstVectorRef x) {
    Vector g(x.size());
    for (Eigen::Index i = 0; i < x.size(); ++i) g[i] = 2.0 * static_cast<double>(i + 1) * x[i];
    g[0] += std::cos(x[0] * x[1]) * x[1];
    g[1] += std::cos(x[0] * x[1]) * x[0];
    return g;
  }
  int outside() const { return outside_.load(); }

 private:
  Bounds bounds_;
  mutable std::atomic<int> outside_{0};
};

const FiniteDifferenceOptions kForward{.scheme = DifferenceScheme::forward};
const FiniteDifferenceOptions kCentral{.scheme = DifferenceScheme::central};

Vector differences(const Problem& problem, const Vector& x, const FiniteDifferenceOptions& options,
                   ThreadPool* pool = nullptr, double* cost = nullptr) {
  Evaluator evaluator(problem, Budget{}, pool);
  Vector g(x.size());
  const double f = finite_difference_gradient(evaluator, x, g, options);
  if (cost != nullptr) *cost = f;
  return g;
}

TEST(FiniteDifference, BothSchemesMatchTheClosedFormGradientInsideTheBox) {
  const Smooth problem(4);
  const Vector x = (Vector(4) << 0.7, -1.3, 2.0, -3.5).finished();
  double cost = 0.0;
  const Vector central = differences(problem, x, kCentral, nullptr, &cost);
  EXPECT_EQ(cost, problem.evaluate(x));
  EXPECT_LT((central - Smooth::gradient(x)).cwiseAbs().maxCoeff(), 1e-8);
  // Forward differences are first order: the error is about h·f''/2 ≈ 1.5e-8 · 8 / 2 here.
  EXPECT_LT((differences(problem, x, kForward) - Smooth::gradient(x)).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_EQ(problem.outside(), 0);
}

TEST(FiniteDifference, EveryPointStaysInsideTheBoxAtABound) {
  const Smooth problem(3);
  // x_0 at its upper bound, x_1 at its lower bound, x_2 inside.
  const Vector x = (Vector(3) << 5.0, -5.0, 0.5).finished();
  for (const auto& options : {kForward, kCentral}) {
    const Vector g = differences(problem, x, options);
    // One-sided at the bounds: first order there, with the step 5·c.
    EXPECT_LT((g - Smooth::gradient(x)).cwiseAbs().maxCoeff(), 1e-3) << g.transpose();
  }
  EXPECT_EQ(problem.outside(), 0);
}

TEST(FiniteDifference, TheQuotientUsesTheSpacingActuallyEvaluated) {
  // On a linear cost a difference quotient is exact up to the cost's rounding only when it
  // divides by the spacing of the two points evaluated, also for a pair cut at a bound.
  const Vector slope = (Vector(3) << 3.0, -2.0, 0.25).finished();
  class Linear final : public Problem {
   public:
    explicit Linear(Vector slope) : slope_(std::move(slope)) {}
    std::string name() const override { return "linear"; }
    const Bounds& bounds() const override { return bounds_; }
    double evaluate(ConstVectorRef x) const override { return slope_.dot(x); }

   private:
    Vector slope_;
    Bounds bounds_{Vector::Zero(3), Vector::Ones(3)};
  } problem(slope);
  const Vector x = (Vector(3) << 1.0 - 1e-7, 0.0, 0.3).finished();
  // (A cut pair divided by its nominal 2h would be off by half; rounding of the cost divided by
  // the forward step is some 3e-8.)
  for (const auto& options : {kForward, kCentral})
    EXPECT_LT((differences(problem, x, options) - slope).cwiseAbs().maxCoeff(), 1e-7);
}

TEST(FiniteDifference, AFixedCoordinateHasAZeroComponentAndIsNotMoved) {
  const Vector lower = (Vector(2) << -5.0, 1.5).finished();
  const Vector upper = (Vector(2) << 5.0, 1.5).finished();
  const Smooth problem(lower, upper);
  const Vector x = (Vector(2) << 0.5, 1.5).finished();
  for (const auto& options : {kForward, kCentral}) {
    const Vector g = differences(problem, x, options);
    EXPECT_EQ(g[1], 0.0);
    EXPECT_NEAR(g[0], Smooth::gradient(x)[0], 1e-6);
  }
  EXPECT_EQ(problem.outside(), 0);
}

TEST(FiniteDifference, IsOneCountedBatchIndependentOfTheThreadPool) {
  const Smooth problem(5);
  const Vector x = (Vector(5) << 0.1, 0.2, -0.3, 4.0, -4.9).finished();
  ThreadPool pool(4);
  for (const auto& [options, points] : {std::pair{kForward, 6}, std::pair{kCentral, 11}}) {
    Evaluator evaluator(problem, Budget{}, &pool);
    Vector g(5);
    (void)finite_difference_gradient(evaluator, x, g, options);
    EXPECT_EQ(evaluator.evaluations(), points);
    const Vector inline_g = differences(problem, x, options);
    for (Eigen::Index i = 0; i < 5; ++i) EXPECT_EQ(g[i], inline_g[i]) << i;
  }
}

TEST(FiniteDifference, ABudgetThatRunsOutLeavesTheRestUnevaluated) {
  const Smooth problem(3);
  Budget budget;
  budget.evaluations = 4;
  Evaluator evaluator(problem, budget, nullptr);
  Vector g(3);
  const double f = finite_difference_gradient(evaluator, Vector::Constant(3, 0.5), g, kCentral);
  EXPECT_TRUE(std::isfinite(f));
  EXPECT_EQ(evaluator.evaluations(), 4);
  EXPECT_TRUE(evaluator.exhausted());
}

TEST(FiniteDifference, DefaultStepsAreTheUsualBalance) {
  const double eps = std::numeric_limits<double>::epsilon();
  EXPECT_EQ(relative_step(kForward), std::sqrt(eps));
  EXPECT_EQ(relative_step(kCentral), std::cbrt(eps));
  EXPECT_EQ(relative_step({.relative_step = 1e-4}), 1e-4);
}

TEST(FiniteDifference, BadArgumentsAreUsageErrors) {
  const Smooth problem(3);
  Evaluator evaluator(problem, Budget{}, nullptr);
  Vector g(3), short_g(2);
  const Vector x = Vector::Zero(3);
  EXPECT_THROW(finite_difference_gradient(evaluator, Vector::Zero(2), g), Error);
  EXPECT_THROW(finite_difference_gradient(evaluator, x, short_g), Error);
  EXPECT_THROW(finite_difference_gradient(evaluator, x, g, {.relative_step = 0.0}), Error);
  EXPECT_EQ(evaluator.evaluations(), 0);
}

}  // namespace
}  // namespace columba
