// The exact gradient and the least-squares Jacobian against central differences, and the
// least-squares identity Σ r² = J on a feasible path.

#include "gradient.hpp"

#include <gtest/gtest.h>

#include <random>

#include "cost.hpp"
#include "least_squares.hpp"
#include "uav_test_util.hpp"

namespace columba::uav {
namespace {

using test::central_difference;
using test::random_point;

// |g_i − fd_i| ≤ 1e-6·‖g‖_∞ for every i: relative to the gradient's scale, since a component
// that nearly cancels is only known to the finite difference's rounding error.
void expect_matches_differences(const Vector& exact, const Vector& numeric,
                                const std::string& where) {
  const double scale = std::max(exact.lpNorm<Eigen::Infinity>(), 1.0);
  for (Eigen::Index i = 0; i < exact.size(); ++i) {
    EXPECT_NEAR(exact[i], numeric[i], 1e-6 * scale) << where << ", component " << i;
  }
}

class GradientOnMap : public ::testing::TestWithParam<std::string> {};

TEST_P(GradientOnMap, MatchesCentralDifferencesAtRandomPoints) {
  const Model m = test::bundled_model(GetParam());
  std::mt19937_64 engine(11);
  const auto f = [&m](const Vector& x) { return cost(m, x.data()); };
  for (int trial = 0; trial < 5; ++trial) {
    const Vector x = random_point(m, engine);
    Vector gradient(m.dimension());
    EXPECT_EQ(cost_and_gradient(m, x.data(), gradient.data()), cost(m, x.data()));
    Vector numeric(m.dimension());
    for (int i = 0; i < m.dimension(); ++i) numeric[i] = central_difference(f, x, i);
    expect_matches_differences(gradient, numeric, GetParam() + " trial " + std::to_string(trial));
  }
}

TEST_P(GradientOnMap, LeastSquaresJacobianMatchesCentralDifferences) {
  auto s = nlohmann::json::parse(bundled_map(GetParam()));
  s["waypoints"] = 4;  // keeps the dense Jacobian small
  const Model m = test::model_of(s);
  const Eigen::Index rows = residual_count(m);
  std::mt19937_64 engine(13);
  for (int trial = 0; trial < 3; ++trial) {
    const Vector x = random_point(m, engine);
    Vector r(rows);
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> jacobian(rows,
                                                                                    m.dimension());
    residuals(m, x.data(), r.data(), jacobian.data());
    for (int i = 0; i < m.dimension(); ++i) {
      Vector numeric(rows);
      for (Eigen::Index row = 0; row < rows; ++row) {
        const auto f = [&](const Vector& p) {
          Vector out(rows);
          residuals(m, p.data(), out.data(), nullptr);
          return out[row];
        };
        numeric[row] = central_difference(f, x, i);
      }
      expect_matches_differences(jacobian.col(i), numeric,
                                 GetParam() + " column " + std::to_string(i));
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Maps, GradientOnMap, ::testing::Values("map1", "map2", "map3"));

TEST(LeastSquares, CountsEveryBlock) {
  const Model m = test::bundled_model("map3");  // W = 30, K = 8
  const Eigen::Index n = 31, c = 6 * 30 + 7;
  EXPECT_EQ(residual_count(m), 3 * n + n + 5 * n * 8 + c + c * 8);
}

TEST(LeastSquares, SumOfSquaresEqualsTheCostOnAFeasiblePath) {
  // map1's terrain and endpoints, one threat 20 km to the left of the track: flying straight at
  // z = 10 (above the highest terrain, 8) is feasible and still pays a threat cost.
  auto s = nlohmann::json::parse(bundled_map("map1"));
  const Model base = test::model_of(s);
  const double mid_x = (18 + 90) / 2.0 + 20 * base.nx, mid_y = (20 + 105) / 2.0 + 20 * base.ny;
  s["threats"] = {{{"x", mid_x}, {"y", mid_y}, {"radius", 5}, {"level", 46080}}};
  const Model m = test::model_of(s);
  const Vector x = test::straight_line(m, 10);
  Workspace& ws = thread_workspace(m);
  const CostTerms terms = forward(m, x.data(), ws, false);
  ASSERT_EQ(terms.violation, 0);
  ASSERT_GT(terms.threat, 0);
  Vector r(residual_count(m));
  residuals(m, x.data(), r.data(), nullptr);
  EXPECT_NEAR(r.squaredNorm(), terms.total, 1e-12 * terms.total);
}

TEST(LeastSquares, PenaltiesEnterAsSquaredHinges) {
  const Model m = test::model_of(test::small_scenario());
  const double x[3] = {5, 0, 0.3};  // P_1 is 0.2 below terrain + clearance, nothing else is
  const CostTerms terms = forward(m, x, thread_workspace(m), false);
  Vector r(residual_count(m));
  residuals(m, x, r.data(), nullptr);
  // Σ r² = J − μ·violation + μ·Σ hinge²; the samples near P_1 are below too.
  double squared_hinges = 0;
  Workspace& ws = thread_workspace(m);
  forward(m, x, ws, false);
  for (int j = 0; j < m.check_count(); ++j)
    squared_hinges += terrain_hinge(m, ws, j) * terrain_hinge(m, ws, j);
  EXPECT_GT(terms.violation, 0);
  EXPECT_NEAR(r.squaredNorm(),
              terms.total - m.penalty * terms.violation + m.penalty * squared_hinges,
              1e-10 * terms.total);
}

}  // namespace
}  // namespace columba::uav
