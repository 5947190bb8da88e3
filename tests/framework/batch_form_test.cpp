// The batch form: one call per population for a problem that offers one, with the results of the
// columns' single evaluations (costs, counts, best point, budget, checks), and a run that gives
// the same bits with and without it.

#include "columba/batch_form.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <limits>

#include "columba/evaluator.hpp"
#include "columba/random.hpp"
#include "columba/run.hpp"
#include "framework_test_support.hpp"
#include "test_support.hpp"

namespace columba {
namespace {

using ::testing::HasSubstr;

// The same problem with or without a batch form, counting its calls: f = |x|^2 (NaN where
// x_0 > nan_above), g(x) = x_0 - 0.5 <= 0, cost = f + 10 * max(0, g).
class Quadratic : public Problem {
 public:
  explicit Quadratic(Eigen::Index dimension, double nan_above = 2.0)
      : bounds_{Vector::Constant(dimension, -1.0), Vector::Constant(dimension, 1.0)},
        nan_above_(nan_above) {}
  std::string name() const override { return "quadratic"; }
  const Bounds& bounds() const override { return bounds_; }
  double evaluate(ConstVectorRef x) const override {
    ++single_calls;
    return cost_of(x);
  }
  bool has_constraints() const override { return true; }
  Eigen::Index constraint_count() const override { return 1; }
  ConstrainedValue evaluate_constrained(ConstVectorRef x, VectorRef g) const override {
    ++single_calls;
    g[0] = x[0] - 0.5;
    return {objective(x), cost_of(x)};
  }
  mutable std::atomic<long> single_calls{0};

 protected:
  double objective(ConstVectorRef x) const {
    return x[0] > nan_above_ ? std::numeric_limits<double>::quiet_NaN() : x.squaredNorm();
  }
  double cost_of(ConstVectorRef x) const { return objective(x) + 10.0 * std::max(0.0, x[0] - 0.5); }

 private:
  Bounds bounds_;
  double nan_above_;
};

class BatchQuadratic final : public Quadratic, public BatchForm {
 public:
  using Quadratic::Quadratic;
  void evaluate_batch(Eigen::Ref<const Population> points, VectorRef costs) const override {
    ++batch_calls;
    batch_sizes += points.cols();
    for (Eigen::Index j = 0; j < points.cols(); ++j) costs[j] = cost_of(points.col(j));
  }
  void evaluate_constrained_batch(Eigen::Ref<const Population> points, VectorRef objectives,
                                  VectorRef costs, Eigen::Ref<Eigen::MatrixXd> g) const override {
    ++batch_calls;
    for (Eigen::Index j = 0; j < points.cols(); ++j) {
      objectives[j] = objective(points.col(j));
      costs[j] = cost_of(points.col(j));
      g(0, j) = points(0, j) - 0.5;
    }
  }
  mutable std::atomic<long> batch_calls{0};
  mutable std::atomic<long> batch_sizes{0};
};

Population points(Eigen::Index dimension, Eigen::Index count) {
  Random random(3);
  Population p(dimension, count);
  for (Eigen::Index j = 0; j < count; ++j)
    for (Eigen::Index i = 0; i < dimension; ++i) p(i, j) = random.uniform(-1.0, 0.85);
  return p;
}

TEST(BatchForm, IsFoundOnlyOnAProblemThatOffersOne) {
  EXPECT_EQ(batch_form(Quadratic(2)), nullptr);
  const BatchQuadratic batch(2);
  EXPECT_EQ(batch_form(batch), &batch);
}

TEST(BatchForm, APopulationIsOneCallWithTheCostsAndBestOfSingleEvaluations) {
  const Population p = points(3, 40);
  Quadratic single(3);
  BatchQuadratic batch(3);
  Budget budget;
  budget.evaluations = 30;
  Evaluator one_by_one(single, budget, nullptr), at_once(batch, budget, nullptr);
  const Vector expected = one_by_one.evaluate_batch(p), got = at_once.evaluate_batch(p);
  EXPECT_EQ(batch.batch_calls, 1);
  EXPECT_EQ(batch.batch_sizes, 30);  // the budget's share only
  EXPECT_EQ(batch.single_calls, 0);
  EXPECT_EQ(got, expected);  // bit for bit, +inf beyond the budget included
  EXPECT_EQ(at_once.evaluations(), 30);
  EXPECT_EQ(at_once.best_x(), one_by_one.best_x());
  EXPECT_EQ(at_once.best_cost(), one_by_one.best_cost());
  EXPECT_EQ(at_once.evaluate_batch(p),
            Vector::Constant(40, std::numeric_limits<double>::infinity()));
  EXPECT_EQ(batch.batch_calls, 1);  // nothing left: not called
}

TEST(BatchForm, AConstrainedPopulationIsOneCallWithTheSameObjectivesAndViolations) {
  const Population p = points(2, 25);
  Quadratic single(2);
  BatchQuadratic batch(2);
  Evaluator one_by_one(single, {}, nullptr), at_once(batch, {}, nullptr);
  Vector f1(25), v1(25), f2(25), v2(25);
  one_by_one.evaluate_constrained_batch(p, f1, v1);
  at_once.evaluate_constrained_batch(p, f2, v2);
  EXPECT_EQ(batch.batch_calls, 1);
  EXPECT_EQ(f2, f1);
  EXPECT_EQ(v2, v1);
  EXPECT_EQ(at_once.best_x(), one_by_one.best_x());
  EXPECT_EQ(at_once.best_feasible(), one_by_one.best_feasible());
}

TEST(BatchForm, ABadCostInABatchIsTheSameErrorNamingThePoint) {
  Population p = points(2, 5);
  p(0, 3) = 0.95;  // objective NaN there
  BatchQuadratic batch(2, 0.9);
  Evaluator evaluator(batch, {}, nullptr);
  const Error e = test::expect_error([&] { evaluator.evaluate_batch(p); });
  EXPECT_THAT(e.what(), HasSubstr("problem 'quadratic' returned NaN at x = [0.94999999999999996"));
}

TEST(BatchForm, ARunGivesTheSameBitsWithAndWithoutIt) {
  RunSettings settings;
  settings.seed = 11;
  settings.budget.evaluations = 600;
  Quadratic single(4);
  BatchQuadratic batch(4);
  auto solver = test::bundled_registry().make_solver("pso", {{"population", 20}});
  const Result a = run_solver(single, *solver, {}, settings);
  const Result b = run_solver(batch, *solver, {}, settings);
  EXPECT_EQ(b.best_x, a.best_x);
  EXPECT_EQ(b.best_cost, a.best_cost);
  EXPECT_EQ(b.evaluations, a.evaluations);
  EXPECT_EQ(batch.single_calls, 0);
  EXPECT_EQ(batch.batch_calls, a.evaluations / 20);  // one call per swarm of 20
}

}  // namespace
}  // namespace columba
