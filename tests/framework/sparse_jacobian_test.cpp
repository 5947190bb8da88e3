// The constrained form's sparse Jacobian: the structure check names the entry at fault, the
// Problem defaults stand behind any problem with dense derivatives, and the evaluator counts a
// sparse evaluation once and refuses one beyond the budget.

#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <vector>

#include "columba/error.hpp"
#include "columba/evaluator.hpp"
#include "framework_test_support.hpp"

namespace columba {
namespace {

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// f = x0² + x1² + x2² with g0 = x0 − x1 and g1 = x2² − 1 on [−2, 2]³: dense derivatives only,
// or (sparse = true) the three entries (0, 0), (0, 1), (1, 2) listed by the problem itself.
class TwoRows final : public Problem {
 public:
  explicit TwoRows(bool sparse) : sparse_(sparse) {}
  std::string name() const override { return "two_rows"; }
  const Bounds& bounds() const override { return bounds_; }
  double evaluate(ConstVectorRef x) const override { return x.squaredNorm(); }
  bool has_constraints() const override { return true; }
  Eigen::Index constraint_count() const override { return 2; }
  ConstrainedValue evaluate_constrained(ConstVectorRef x, VectorRef g) const override {
    g << x[0] - x[1], x[2] * x[2] - 1;
    return {x.squaredNorm(), x.squaredNorm()};
  }
  bool has_constraint_derivatives() const override { return true; }
  ConstrainedValue evaluate_constrained_with_derivatives(ConstVectorRef x, VectorRef g,
                                                         VectorRef gradient,
                                                         double* jacobian) const override {
    Eigen::Map<RowMajor> j(jacobian, 2, 3);
    j << 1, -1, 0, 0, 0, 2 * x[2];
    gradient = 2 * x;
    return evaluate_constrained(x, g);
  }
  bool has_sparse_constraint_jacobian() const override { return sparse_; }
  std::vector<JacobianEntry> constraint_jacobian_structure() const override {
    if (!sparse_) return Problem::constraint_jacobian_structure();
    return {{0, 0}, {0, 1}, {1, 2}};
  }
  ConstrainedValue evaluate_constrained_with_sparse_jacobian(ConstVectorRef x, VectorRef g,
                                                             VectorRef gradient,
                                                             VectorRef values) const override {
    if (!sparse_) return Problem::evaluate_constrained_with_sparse_jacobian(x, g, gradient, values);
    values << 1, -1, 2 * x[2];
    gradient = 2 * x;
    return evaluate_constrained(x, g);
  }

 private:
  bool sparse_;
  Bounds bounds_{Vector::Constant(3, -2.0), Vector::Constant(3, 2.0)};
};

std::string structure_error(const Problem& problem, const std::vector<JacobianEntry>& structure) {
  try {
    check_jacobian_structure(problem, structure);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(SparseJacobian, StructureCheckNamesTheEntryAtFault) {
  const TwoRows problem(true);
  EXPECT_EQ(structure_error(problem, problem.constraint_jacobian_structure()), "");
  EXPECT_EQ(structure_error(problem, {}), "");
  const std::string unsorted = structure_error(problem, {{0, 1}, {0, 0}});
  EXPECT_NE(unsorted.find("entry 1 (0, 0)"), std::string::npos) << unsorted;
  EXPECT_NE(unsorted.find("sorted"), std::string::npos) << unsorted;
  const std::string repeated = structure_error(problem, {{0, 0}, {0, 0}});
  EXPECT_NE(repeated.find("repeats"), std::string::npos) << repeated;
  const std::string outside = structure_error(problem, {{2, 0}});
  EXPECT_NE(outside.find("outside the 2 x 3"), std::string::npos) << outside;
  EXPECT_NE(outside.find("two_rows"), std::string::npos) << outside;
}

TEST(SparseJacobian, DefaultsListEveryEntryAndCopyTheDenseValues) {
  const TwoRows problem(false);
  const std::vector<JacobianEntry> structure = problem.constraint_jacobian_structure();
  ASSERT_EQ(structure.size(), 6u);
  EXPECT_EQ(structure[4], (JacobianEntry{1, 1}));
  Vector g(2), gradient(3), values(6);
  const Vector x = Vector::LinSpaced(3, 0.5, 1.5);
  problem.evaluate_constrained_with_sparse_jacobian(x, g, gradient, values);
  Vector expected(6);
  expected << 1, -1, 0, 0, 0, 3;
  EXPECT_EQ(values, expected);
  EXPECT_EQ(gradient, 2 * x);
}

TEST(SparseJacobian, ADeclaredSparseFormMustBeEvaluatedByTheProblem) {
  class Unfinished final : public Problem {
   public:
    std::string name() const override { return "unfinished"; }
    const Bounds& bounds() const override { return bounds_; }
    double evaluate(ConstVectorRef) const override { return 0; }
    bool has_constraints() const override { return true; }
    Eigen::Index constraint_count() const override { return 1; }
    bool has_constraint_derivatives() const override { return true; }
    bool has_sparse_constraint_jacobian() const override { return true; }

   private:
    Bounds bounds_{Vector::Zero(1), Vector::Ones(1)};
  } problem;
  Vector g(1), gradient(1), values(1);
  EXPECT_THROW(
      problem.evaluate_constrained_with_sparse_jacobian(Vector::Zero(1), g, gradient, values),
      Error);
}

TEST(SparseJacobian, EvaluatorCountsOneEvaluationAndRespectsTheBudget) {
  const TwoRows problem(true);
  Budget budget;
  budget.evaluations = 1;
  Evaluator evaluator(problem, budget, nullptr);
  Vector g(2), gradient(3), values(3);
  const ConstrainedValue first =
      evaluator.evaluate_constrained_with_sparse_jacobian(Vector::Ones(3), g, gradient, values);
  EXPECT_EQ(first.objective, 3.0);
  EXPECT_EQ(evaluator.evaluations(), 1);
  EXPECT_EQ(values[2], 2.0);
  const ConstrainedValue refused =
      evaluator.evaluate_constrained_with_sparse_jacobian(Vector::Zero(3), g, gradient, values);
  EXPECT_EQ(refused.cost, std::numeric_limits<double>::infinity());
  EXPECT_EQ(values, Vector::Zero(3));
  EXPECT_EQ(evaluator.evaluations(), 1);
}

}  // namespace
}  // namespace columba
