// The constrained form's sparse Jacobian: a valid structure (sorted, no duplicates, in range)
// that covers every nonzero of the dense Jacobian, banded (at most six entries a row), and values
// equal to the dense entries bit for bit at sorted points; at a point out of order, the values
// at its sorted form; without the order rows, the dense defaults. The Lagrangian's Hessian
// structure covers every second derivative of f and of every row, found by differences of the
// exact first derivatives.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "constraints.hpp"
#include "uav_problem.hpp"
#include "uav_test_util.hpp"

namespace columba::uav {
namespace {

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct Dense {
  Vector g, gradient;
  RowMajor jacobian;
};

Dense dense_at(const Problem& problem, const Vector& x) {
  Dense d{Vector(problem.constraint_count()), Vector(problem.dimension()),
          RowMajor(problem.constraint_count(), problem.dimension())};
  problem.evaluate_constrained_with_derivatives(x, d.g, d.gradient, d.jacobian.data());
  return d;
}

Model with_waypoints(const std::string& map, int waypoints) {
  return test::scenario_with_waypoints(map, waypoints);
}

class SparseJacobianOnMap : public ::testing::TestWithParam<std::string> {};

TEST_P(SparseJacobianOnMap, StructureIsValidAndBanded) {
  const UavPathProblem problem(with_waypoints(GetParam(), 12));
  ASSERT_TRUE(problem.has_sparse_constraint_jacobian());
  const std::vector<JacobianEntry> structure = problem.constraint_jacobian_structure();
  EXPECT_NO_THROW(check_jacobian_structure(problem, structure));
  std::vector<int> per_row(static_cast<std::size_t>(problem.constraint_count()), 0);
  for (const JacobianEntry& e : structure) ++per_row[static_cast<std::size_t>(e.row)];
  EXPECT_LE(*std::max_element(per_row.begin(), per_row.end()), 6);
  EXPECT_LT(structure.size(),
            static_cast<std::size_t>(problem.constraint_count() * problem.dimension()) / 4);
}

TEST_P(SparseJacobianOnMap, ValuesAreTheDenseEntriesAndTheStructureCoversEveryNonzero) {
  const UavPathProblem problem(with_waypoints(GetParam(), 9));
  const std::vector<JacobianEntry> structure = problem.constraint_jacobian_structure();
  RowMajor listed = RowMajor::Zero(problem.constraint_count(), problem.dimension());
  for (const JacobianEntry& e : structure) listed(e.row, e.column) = 1;
  std::mt19937_64 engine(21);
  for (int trial = 0; trial < 8; ++trial) {
    const Vector x =
        sorted_along_track(problem.model(), test::random_point(problem.model(), engine));
    const Dense dense = dense_at(problem, x);
    Vector g(problem.constraint_count()), gradient(problem.dimension());
    Vector values(static_cast<Eigen::Index>(structure.size()));
    const ConstrainedValue sparse =
        problem.evaluate_constrained_with_sparse_jacobian(x, g, gradient, values);
    EXPECT_EQ(g, dense.g);
    EXPECT_EQ(gradient, dense.gradient);
    EXPECT_EQ(sparse.cost, problem.evaluate(x));
    for (Eigen::Index r = 0; r < dense.jacobian.rows(); ++r)
      for (Eigen::Index c = 0; c < dense.jacobian.cols(); ++c)
        if (dense.jacobian(r, c) != 0) {
          EXPECT_EQ(listed(r, c), 1) << "nonzero (" << r << ", " << c << ") is not listed";
        }
    for (std::size_t k = 0; k < structure.size(); ++k)
      ASSERT_EQ(values[static_cast<Eigen::Index>(k)],
                dense.jacobian(structure[k].row, structure[k].column))
          << "entry " << k << " (" << structure[k].row << ", " << structure[k].column << ")";
  }
}

TEST_P(SparseJacobianOnMap, HessianStructureCoversEverySecondDerivative) {
  const UavPathProblem problem(with_waypoints(GetParam(), 7));
  const std::vector<JacobianEntry> lower = problem.lagrangian_hessian_structure();
  EXPECT_NO_THROW(check_hessian_structure(problem, lower));
  const Eigen::Index n = problem.dimension();
  Eigen::MatrixXi listed = Eigen::MatrixXi::Zero(n, n);
  for (const JacobianEntry& e : lower) listed(e.row, e.column) = listed(e.column, e.row) = 1;
  EXPECT_EQ(listed.sum(), 2 * static_cast<int>(lower.size()) - n) << "the diagonal is listed";
  std::mt19937_64 engine(27);
  for (int trial = 0; trial < 4; ++trial) {
    const Vector x =
        sorted_along_track(problem.model(), test::random_point(problem.model(), engine));
    for (Eigen::Index j = 0; j < n; ++j) {
      // Column j of ∇²f and of every ∇²g_i, by central differences of the exact derivatives.
      const double h = 1e-5 * std::max(1.0, std::abs(x[j]));
      Vector high = x, low = x;
      high[j] += h;
      low[j] -= h;
      const Dense a = dense_at(problem, high), b = dense_at(problem, low);
      const Vector f_column = (a.gradient - b.gradient) / (2 * h);
      const RowMajor g_column = (a.jacobian - b.jacobian) / (2 * h);
      for (Eigen::Index i = 0; i < n; ++i) {
        if (listed(i, j) == 1) continue;
        const double scale = 1e-4 * (1 + a.gradient.cwiseAbs().maxCoeff());
        EXPECT_LE(std::abs(f_column[i]), scale) << "∂²f/∂x" << i << "∂x" << j << " unlisted";
        EXPECT_LE(g_column.col(i).cwiseAbs().maxCoeff(),
                  1e-4 * (1 + a.jacobian.cwiseAbs().maxCoeff()))
            << "∂²g/∂x" << i << "∂x" << j << " unlisted";
      }
    }
  }
}

// ridge-plus-02: a raster, so also the whole-segment checks' rows (segment_peaks.hpp).
INSTANTIATE_TEST_SUITE_P(Maps, SparseJacobianOnMap,
                         ::testing::Values("map1", "map2", "map3", "suite/ridge-plus-02"));

TEST(SparseJacobian, OutOfOrderPointsGetTheValuesOfTheirSortedForm) {
  const UavPathProblem problem(with_waypoints("map2", 7));
  const auto nnz = static_cast<Eigen::Index>(problem.constraint_jacobian_structure().size());
  std::mt19937_64 engine(23);
  const Vector x = test::random_point(problem.model(), engine);
  const Vector sorted = problem.canonical_point(x);
  ASSERT_NE(x, sorted) << "the random point should be out of order";
  Vector g(problem.constraint_count()), gradient(problem.dimension()), values(nnz);
  Vector g_sorted = g, gradient_sorted = gradient, values_sorted = values;
  problem.evaluate_constrained_with_sparse_jacobian(x, g, gradient, values);
  problem.evaluate_constrained_with_sparse_jacobian(sorted, g_sorted, gradient_sorted,
                                                    values_sorted);
  EXPECT_EQ(values, values_sorted);
  // g is the path's, which sorting does not change (up to the order rows, which are the
  // vector's).
  const Eigen::Index path_rows = g.size() - (problem.model().waypoints - 1);
  EXPECT_EQ(g.head(path_rows), g_sorted.head(path_rows));
}

TEST(SparseJacobian, WithoutOrderRowsTheDenseDefaultsStandIn) {
  const UavPathProblem problem(with_waypoints("map1", 5), false);
  EXPECT_FALSE(problem.has_sparse_constraint_jacobian());
  const std::vector<JacobianEntry> structure = problem.constraint_jacobian_structure();
  ASSERT_EQ(structure.size(),
            static_cast<std::size_t>(problem.constraint_count() * problem.dimension()));
  std::mt19937_64 engine(25);
  const Vector x = sorted_along_track(problem.model(), test::random_point(problem.model(), engine));
  const Dense dense = dense_at(problem, x);
  Vector g(problem.constraint_count()), gradient(problem.dimension());
  Vector values(static_cast<Eigen::Index>(structure.size()));
  problem.evaluate_constrained_with_sparse_jacobian(x, g, gradient, values);
  EXPECT_EQ(values, dense.jacobian.reshaped<Eigen::RowMajor>());
}

}  // namespace
}  // namespace columba::uav
