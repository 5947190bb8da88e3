// The evaluator on a constrained form: one evaluation per point for f, g and the cost, the
// feasible-before-infeasible rule for the best point, batches that do not depend on the thread
// count, the budget, and charge() for work the evaluator does not see.

#include <gtest/gtest.h>

#include <limits>

#include "columba/evaluator.hpp"
#include "columba/random.hpp"
#include "framework_test_support.hpp"

namespace columba {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// f = Σ x_i on [−1, 1]^D with one constraint, g = 0.5 − x_0 (feasible: x_0 >= 0.5); the cost
// adds a deliberately weak penalty, so an infeasible point can be cheaper than a feasible one.
class HalfSpace final : public Problem {
 public:
  explicit HalfSpace(Eigen::Index dimension)
      : bounds_{Vector::Constant(dimension, -1.0), Vector::Constant(dimension, 1.0)} {}
  std::string name() const override { return "half_space"; }
  const Bounds& bounds() const override { return bounds_; }
  double evaluate(ConstVectorRef x) const override {
    Vector g(1);
    return evaluate_constrained(x, g).cost;
  }
  bool has_constraints() const override { return true; }
  Eigen::Index constraint_count() const override { return 1; }
  double constraint_tolerance() const override { return 1e-9; }
  ConstrainedValue evaluate_constrained(ConstVectorRef x, VectorRef g) const override {
    g[0] = 0.5 - x[0];
    const double f = x.sum();
    return {f, f + 0.1 * std::max(g[0], 0.0)};
  }

 private:
  Bounds bounds_;
};

Vector point(std::initializer_list<double> values) {
  Vector x(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (const double v : values) x[i++] = v;
  return x;
}

TEST(ConstrainedEvaluator, FeasiblePointsComeBeforeCheaperInfeasibleOnes) {
  const HalfSpace problem(2);
  Evaluator evaluator(problem, {}, nullptr);
  Vector g(1);
  evaluator.evaluate_constrained(point({0.0, -1.0}), g);  // infeasible, cost −1 + 0.05
  EXPECT_FALSE(evaluator.best_feasible());
  const ConstrainedValue feasible = evaluator.evaluate_constrained(point({0.6, 0.0}), g);
  EXPECT_DOUBLE_EQ(feasible.objective, 0.6);
  EXPECT_TRUE(evaluator.best_feasible());
  EXPECT_DOUBLE_EQ(evaluator.best_cost(), 0.6);
  evaluator.evaluate_constrained(point({-1.0, -1.0}), g);  // cheaper still, infeasible
  EXPECT_DOUBLE_EQ(evaluator.best_cost(), 0.6);
  evaluator.evaluate_constrained(point({0.5, -0.5}), g);  // on the boundary: feasible, cheaper
  EXPECT_DOUBLE_EQ(evaluator.best_cost(), 0.0);
  EXPECT_EQ(evaluator.evaluations(), 4);
}

TEST(ConstrainedEvaluator, ViolationIsTheExcessOverTheTolerance) {
  const HalfSpace problem(1);
  Evaluator evaluator(problem, {}, nullptr);
  EXPECT_EQ(evaluator.violation(point({1e-9})), 0.0);
  EXPECT_DOUBLE_EQ(evaluator.violation(point({0.25})), 0.25 - 1e-9);
  EXPECT_EQ(evaluator.violation(point({-3.0})), 0.0);
}

TEST(ConstrainedEvaluator, BatchesAreTheSameOnOneThreadOrTwoAndRespectTheBudget) {
  const HalfSpace problem(3);
  Random random(5);
  Population population(3, 17);
  for (Eigen::Index j = 0; j < population.cols(); ++j)
    for (Eigen::Index i = 0; i < 3; ++i) population(i, j) = random.uniform(-1.0, 1.0);
  Budget budget;
  budget.evaluations = 12;
  Vector objectives[2], violations[2], best[2];
  for (int threads : {1, 2}) {
    ThreadPool pool(threads);
    Evaluator evaluator(problem, budget, &pool);
    Vector f(17), v(17);
    evaluator.evaluate_constrained_batch(population, f, v);
    objectives[threads - 1] = f;
    violations[threads - 1] = v;
    best[threads - 1] = evaluator.best_x();
    EXPECT_EQ(evaluator.evaluations(), 12);
    EXPECT_EQ(f[12], kInf);
    EXPECT_EQ(v[16], kInf);
    for (Eigen::Index j = 0; j < 12; ++j) {
      EXPECT_DOUBLE_EQ(f[j], population.col(j).sum());
      EXPECT_DOUBLE_EQ(v[j], std::max(0.5 - population(0, j) - 1e-9, 0.0));
    }
  }
  EXPECT_EQ(objectives[0], objectives[1]);
  EXPECT_EQ(violations[0], violations[1]);
  EXPECT_EQ(best[0], best[1]);
}

TEST(ConstrainedEvaluator, NoBudgetLeftMeansNoEvaluation) {
  const HalfSpace problem(2);
  Budget budget;
  budget.evaluations = 1;
  Evaluator evaluator(problem, budget, nullptr);
  Vector g(1);
  evaluator.evaluate_constrained(point({0.6, 0.0}), g);
  const ConstrainedValue none = evaluator.evaluate_constrained(point({0.7, 0.0}), g);
  EXPECT_EQ(none.objective, kInf);
  EXPECT_EQ(g[0], kInf);
  EXPECT_EQ(evaluator.evaluations(), 1);
}

TEST(ConstrainedEvaluator, PlainEvaluationsRankByCostAsBefore) {
  test::FunctionProblem problem("quad", 2, test::sum_of_squares);
  Evaluator evaluator(problem, {}, nullptr);
  test::evaluate_one(evaluator, Vector::Constant(2, 0.5));
  test::evaluate_one(evaluator, Vector::Constant(2, 0.1));
  test::evaluate_one(evaluator, Vector::Constant(2, 0.3));
  EXPECT_DOUBLE_EQ(evaluator.best_cost(), 0.02);
  EXPECT_TRUE(evaluator.best_feasible());
}

TEST(ConstrainedEvaluator, ChargeCountsOutsideWorkAndStopsAtTheBudget) {
  test::FunctionProblem problem("quad", 2, test::sum_of_squares);
  Budget budget;
  budget.evaluations = 10;
  Evaluator evaluator(problem, budget, nullptr);
  EXPECT_TRUE(evaluator.charge(7));
  EXPECT_EQ(evaluator.remaining(), 3);
  EXPECT_FALSE(evaluator.charge(5));
  EXPECT_EQ(evaluator.evaluations(), 10);
  EXPECT_TRUE(evaluator.exhausted());
}

}  // namespace
}  // namespace columba
