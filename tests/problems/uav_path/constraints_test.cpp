// The constrained form: f + μ·violation = J, g <= 0 exactly when the violation is 0 (on sorted
// vectors), and ∇f and the Jacobian of g against central differences; the path form: its
// decomposition sums to J, validity agrees with the violation, waypoints round-trip.

#include "constraints.hpp"

#include <gtest/gtest.h>

#include <random>

#include "cost.hpp"
#include "path_form.hpp"
#include "uav_problem.hpp"
#include "uav_test_util.hpp"

namespace columba::uav {
namespace {

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

using test::central_difference;

Vector random_sorted_point(const Model& m, std::mt19937_64& engine) {
  return sorted_along_track(m, test::random_point(m, engine));
}

Model small_bundled(const std::string& map, int waypoints) {
  return test::scenario_with_waypoints(map, waypoints);
}

class ConstrainedOnMap : public ::testing::TestWithParam<std::string> {};

TEST_P(ConstrainedOnMap, ObjectivePlusPenaltyIsTheCost) {
  const Model m = test::bundled_model(GetParam());
  std::mt19937_64 engine(3);
  Vector g(constraint_count(m, true));
  for (int trial = 0; trial < 20; ++trial) {
    const Vector x = random_sorted_point(m, engine);
    const CostTerms terms = forward(m, x.data(), thread_workspace(m), false);
    const ConstrainedValue value =
        evaluate_constrained(m, x.data(), true, g.data(), nullptr, nullptr);
    EXPECT_EQ(value.cost, cost(m, x.data()));
    EXPECT_NEAR(value.objective + m.penalty * terms.violation, value.cost, 1e-12 * value.cost);
  }
}

// The map's terrain with one threat 20 km beside the track: straight lines from low to high
// cross from infeasible (terrain) to feasible, and random paths hit the threat.
Model with_threat_beside_the_track(const std::string& map) {
  auto s = test::scenario_json(map);
  const Model base = test::model_of(s, test::scenario_dir(map));
  const double mid_x = (base.start.x + base.goal.x) / 2 + 20 * base.nx;
  const double mid_y = (base.start.y + base.goal.y) / 2 + 20 * base.ny;
  s["threats"] = {{{"x", mid_x}, {"y", mid_y}, {"radius", 15}, {"level", 46080}}};
  return test::model_of(s, test::scenario_dir(map));
}

TEST_P(ConstrainedOnMap, FeasibleExactlyWhenTheViolationIsZero) {
  std::mt19937_64 engine(5);
  int feasible = 0, trials = 0;
  for (const Model& m :
       {test::bundled_model(GetParam()), with_threat_beside_the_track(GetParam())}) {
    Vector g(constraint_count(m, true));
    for (int trial = 0; trial < 60; ++trial, ++trials) {
      const Vector x = trial < 30 ? random_sorted_point(m, engine)
                                  : test::straight_line(m, 4.0 + 0.25 * (trial - 30));
      evaluate_constrained(m, x.data(), true, g.data(), nullptr, nullptr);
      const double violation = forward(m, x.data(), thread_workspace(m), false).violation;
      EXPECT_EQ(g.maxCoeff() <= 0, violation == 0) << "trial " << trial;
      feasible += violation == 0;
    }
  }
  EXPECT_GT(feasible, 0);
  EXPECT_LT(feasible, trials);
}

TEST_P(ConstrainedOnMap, DerivativesMatchCentralDifferences) {
  const Model m = small_bundled(GetParam(), 4);
  const int rows = constraint_count(m, true), n = m.dimension();
  std::mt19937_64 engine(7);
  for (int trial = 0; trial < 3; ++trial) {
    const Vector x = random_sorted_point(m, engine);
    Vector g(rows), grad(n);
    RowMajor jacobian(rows, n);
    evaluate_constrained(m, x.data(), true, g.data(), grad.data(), jacobian.data());
    const auto objective = [&](const Vector& p) {
      Vector scratch(rows);
      return evaluate_constrained(m, p.data(), true, scratch.data(), nullptr, nullptr).objective;
    };
    const double scale = std::max(grad.lpNorm<Eigen::Infinity>(), 1.0);
    for (int i = 0; i < n; ++i)
      EXPECT_NEAR(grad[i], central_difference(objective, x, i), 1e-6 * scale) << "∂f/∂x" << i;
    for (int row = 0; row < rows; ++row) {
      const auto constraint = [&](const Vector& p) {
        Vector out(rows);
        evaluate_constrained(m, p.data(), true, out.data(), nullptr, nullptr);
        return out[row];
      };
      for (int i = 0; i < n; ++i)
        EXPECT_NEAR(jacobian(row, i), central_difference(constraint, x, i), 1e-6)
            << "row " << row << ", column " << i;
    }
  }
}

TEST_P(ConstrainedOnMap, PathFormDecomposesTheCost) {
  const Model m = test::bundled_model(GetParam());
  const UavPathForm form(m);
  std::mt19937_64 engine(9);
  for (int trial = 0; trial < 20; ++trial) {
    const Vector x = random_sorted_point(m, engine);
    std::vector<Vector> path = form.decision_to_waypoints(x);
    path.insert(path.begin(), form.start());
    path.push_back(form.goal());
    double sum = 0;
    for (std::size_t j = 0; j < path.size(); ++j) sum += form.vertex_cost(path[j]);
    for (std::size_t i = 1; i < path.size(); ++i) sum += form.segment_cost(path[i - 1], path[i]);
    const double j = cost(m, x.data());
    EXPECT_NEAR(sum, j, 1e-12 * j) << "trial " << trial;
  }
}

TEST_P(ConstrainedOnMap, PathFormRoundTripsAndValidityAgreesWithTheViolation) {
  const Model m = test::bundled_model(GetParam());
  const UavPathForm form(m);
  std::mt19937_64 engine(13);
  for (int trial = 0; trial < 20; ++trial) {
    const Vector x = random_sorted_point(m, engine);
    const Vector back = form.waypoints_to_decision(form.decision_to_waypoints(x));
    EXPECT_NEAR((back - x).lpNorm<Eigen::Infinity>(), 0.0, 1e-9);
    for (const Vector& p : form.decision_to_waypoints(x)) {
      double clearance = 0;
      const bool valid = form.valid(p, &clearance);
      EXPECT_EQ(valid, form.vertex_cost(p) == 0 && clearance >= 0);
    }
  }
  EXPECT_TRUE(form.valid(form.start(), nullptr));
  EXPECT_TRUE(form.workspace().contains(form.goal()));
}

// ridge-plus-02: a raster, so also the whole-segment checks' rows (segment_peaks.hpp).
INSTANTIATE_TEST_SUITE_P(Maps, ConstrainedOnMap,
                         ::testing::Values("map1", "map2", "map3", "suite/ridge-plus-02"));

TEST(ConstrainedForm, CanonicalPointSortsWaypointsAndKeepsTheCost) {
  UavPathProblem problem(test::bundled_model("map2"));
  std::mt19937_64 engine(17);
  std::uniform_real_distribution<double> unit(0, 1);
  Vector x = problem.bounds().lower + (problem.bounds().upper - problem.bounds().lower)
                                          .cwiseProduct(Vector::NullaryExpr(
                                              problem.dimension(), [&] { return unit(engine); }));
  const Vector sorted = problem.canonical_point(x);
  EXPECT_EQ(problem.evaluate(sorted), problem.evaluate(x));
  Vector g(problem.constraint_count());
  problem.evaluate_constrained(sorted, g);
  const int w = problem.model().waypoints;
  for (int i = 0; i + 1 < w; ++i) EXPECT_LE(sorted[i], sorted[i + 1]);
  EXPECT_LE(g.tail(w - 1).maxCoeff(), 0.0);
}

}  // namespace
}  // namespace columba::uav
