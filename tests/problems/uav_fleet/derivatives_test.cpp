// The fleet's derivatives against central differences (columba/finite_difference.hpp): the
// penalised cost's gradient, with separation and arrival rows violated; the constrained form's
// ∇f and Jacobian; the sparse Jacobian's structure and its values, the dense entries bit for bit.
// Also on a sub-problem that holds one vehicle fixed, and on problems screened to some pairs.

#include <gtest/gtest.h>

#include <random>

#include "columba/gradient_check.hpp"
#include "fleet_test_util.hpp"

namespace columba::fleet {
namespace {

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Central differences of every constraint row, column by column.
RowMajor numeric_jacobian(const Problem& problem, const Vector& x, double step) {
  RowMajor j(problem.constraint_count(), problem.dimension());
  Vector high(problem.constraint_count()), low(problem.constraint_count());
  for (Eigen::Index c = 0; c < x.size(); ++c) {
    const double h = step * std::max(1.0, std::abs(x[c]));
    Vector up = x, down = x;
    up[c] += h;
    down[c] -= h;
    problem.evaluate_constrained(up, high);
    problem.evaluate_constrained(down, low);
    j.col(c) = (high - low) / (2 * h);
  }
  return j;
}

void expect_derivatives(const Problem& problem, const Vector& x) {
  const GradientCheck check = check_gradient(problem, x, {1e-7, 1e-5});
  EXPECT_TRUE(check.passed) << check.message;
  RowMajor analytic(problem.constraint_count(), problem.dimension());
  Vector g(problem.constraint_count()), gradient(problem.dimension());
  problem.evaluate_constrained_with_derivatives(x, g, gradient, analytic.data());
  const RowMajor numeric = numeric_jacobian(problem, x, 1e-7);
  for (Eigen::Index r = 0; r < analytic.rows(); ++r) {
    const double scale = std::max(1.0, numeric.row(r).cwiseAbs().maxCoeff());
    const double error = (analytic.row(r) - numeric.row(r)).cwiseAbs().maxCoeff() / scale;
    ASSERT_LT(error, 1e-5) << "row " << r << " of " << analytic.rows();
  }
  const std::vector<JacobianEntry> structure = problem.constraint_jacobian_structure();
  EXPECT_NO_THROW(check_jacobian_structure(problem, structure));
  RowMajor listed = RowMajor::Zero(analytic.rows(), analytic.cols());
  for (const JacobianEntry& e : structure) listed(e.row, e.column) = 1;
  Vector gs(problem.constraint_count()), gradient_s(problem.dimension());
  Vector values(static_cast<Eigen::Index>(structure.size()));
  const ConstrainedValue sparse =
      problem.evaluate_constrained_with_sparse_jacobian(x, gs, gradient_s, values);
  EXPECT_EQ(gs, g);
  EXPECT_EQ(gradient_s, gradient);
  EXPECT_EQ(sparse.cost, problem.evaluate(x));
  for (Eigen::Index r = 0; r < analytic.rows(); ++r)
    for (Eigen::Index c = 0; c < analytic.cols(); ++c)
      if (analytic(r, c) != 0) {
        ASSERT_EQ(listed(r, c), 1) << "(" << r << ", " << c << ")";
      }
  for (std::size_t k = 0; k < structure.size(); ++k)
    ASSERT_EQ(values[static_cast<Eigen::Index>(k)],
              analytic(structure[k].row, structure[k].column));
}

TEST(FleetDerivatives, MatchCentralDifferencesWithSeparationAndArrivalViolated) {
  const auto fleet = test::fleet_of(test::crossing_fleet());
  std::mt19937_64 engine(5);
  for (int trial = 0; trial < 4; ++trial) {
    Vector x = fleet->canonical_point(test::near_straight_lines(*fleet->model(), 1.5, 0.8, engine));
    x[12] = 0.07;  // a and b meet near (20, 20), with arrival times a few seconds apart
    x[25] = 0.07 + 0.002 * trial;
    const nlohmann::json report = fleet->report(x);
    EXPECT_GT(report["separation_violation"].get<double>(), 0) << "trial " << trial;
    expect_derivatives(*fleet, x);
  }
}

TEST(FleetDerivatives, FreeArrivalAndASubProblemAgainstAFixedVehicle) {
  nlohmann::json s = test::crossing_fleet();
  s["arrival"] = {{"mode", "free"}};
  s["vehicles"].push_back(
      {{"name", "c"}, {"start", {0, 20, 2}}, {"goal", {40, 22, 2}}, {"waypoints", 3}});
  const auto fleet = test::fleet_of(s);
  std::mt19937_64 engine(9);
  const Vector full =
      fleet->canonical_point(test::near_straight_lines(*fleet->model(), 1.5, 0.8, engine));
  expect_derivatives(*fleet, full);
  const auto part = fleet->part(2, full, {0});
  EXPECT_EQ(part->dimension(), 3 * 3 + 1);
  EXPECT_EQ(part->path_form(), nullptr);
  const Vector block = full.tail(3 * 3 + 1);
  expect_derivatives(*part, block);
  // The part's cost is vehicle c's and its pair with a; b does not fly.
  const nlohmann::json report = part->report(block);
  EXPECT_EQ(report["vehicles"].size(), 2u);
}

TEST(FleetDerivatives, AProblemScreenedToSomePairs) {
  nlohmann::json s = test::crossing_fleet();
  s["vehicles"].push_back(
      {{"name", "c"}, {"start", {0, 20, 2}}, {"goal", {40, 22, 2}}, {"waypoints", 3}});
  const auto fleet = test::fleet_of(s);
  std::mt19937_64 engine(13);
  const Vector x =
      fleet->canonical_point(test::near_straight_lines(*fleet->model(), 1.5, 0.8, engine));
  std::vector<bool> sampled(9, true);
  sampled[3 * 1 + 2] = false;
  expect_derivatives(*fleet->screened(sampled), x);
  s["arrival"] = {{"mode", "free"}};
  const auto free = test::fleet_of(s);
  expect_derivatives(*free->screened(sampled), x);
}

}  // namespace
}  // namespace columba::fleet
