// spso_uav's path form: start, goal and the workspace are the benchmark's; validity is the
// constrained form's test at the point, bit for bit; waypoints go to the decision vector and back
// in both encodings; the cost does not decompose (J4 spans two segments).

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "columba/error.hpp"
#include "columba/path.hpp"
#include "columba/random.hpp"
#include "spso_test_terrain.hpp"
#include "test_support.hpp"

namespace columba::spso::test {
namespace {

constexpr int kNodes = 3;

// The benchmark's threats (CreateModel.m): centre and radius.
const std::vector<Eigen::Vector3d>& threats() {
  static const std::vector<Eigen::Vector3d> all = {{400, 500, 80}, {600, 200, 70}, {500, 350, 80},
                                                   {350, 200, 70}, {700, 550, 70}, {650, 750, 80}};
  return all;
}

// Half uniform over the workspace widened by 5 %, half within 3 of a collision cylinder's edge.
std::vector<Vector> probe_points(const Bounds& box, int count) {
  Random random(29);
  std::vector<Vector> points;
  for (int k = 0; k < count; ++k) {
    Vector p(3);
    if (k % 2 == 0) {
      for (Eigen::Index i = 0; i < 3; ++i) {
        const double margin = 0.05 * (box.upper[i] - box.lower[i]);
        p[i] = random.uniform(box.lower[i] - margin, box.upper[i] + margin);
      }
    } else {
      const Eigen::Vector3d& t = threats()[static_cast<std::size_t>(k / 2) % threats().size()];
      const double angle = random.uniform(0.0, 2.0 * std::numbers::pi);
      const double r = t[2] + 1.0 + random.uniform(-3.0, 3.0);
      p << t[0] + r * std::cos(angle), t[1] + r * std::sin(angle), random.uniform(100.0, 200.0);
    }
    points.push_back(p);
  }
  return points;
}

TEST(SpsoPathForm, IsTheBenchmarksScenarioWithoutADecomposition) {
  const auto problem = make_spso({{"nodes", kNodes}});
  const PathForm* form = problem->path_form();
  ASSERT_NE(form, nullptr);
  EXPECT_EQ(form->waypoint_count(), kNodes);
  EXPECT_EQ(form->start(), Eigen::Vector3d(200, 100, 150));
  EXPECT_EQ(form->goal(), Eigen::Vector3d(800, 800, 150));
  EXPECT_EQ(form->workspace().lower, Eigen::Vector3d(1, 1, 100));
  EXPECT_EQ(form->workspace().upper, Eigen::Vector3d(1045, 879, 200));
  EXPECT_TRUE(form->valid(form->start()));
  EXPECT_TRUE(form->valid(form->goal()));
  EXPECT_FALSE(form->decomposes());
  EXPECT_THROW((void)form->segment_cost(form->start(), form->goal()), Error);
  EXPECT_THROW((void)form->waypoints_to_decision({form->start()}), Error);
}

// With every node at p, segments 1 .. n − 1 have zero length at p: their threat rows are the
// point's own test, (R + 1) − d, and valid(p) and its clearance must be exactly those.
TEST(SpsoPathForm, ValidityAndClearanceAreTheConstraintRowsAtThePoint) {
  const auto problem = make_spso({{"nodes", kNodes}});
  const PathForm& form = *problem->path_form();
  Vector g(problem->constraint_count());
  int valid_count = 0, invalid_count = 0;
  for (const Vector& p : probe_points(form.workspace(), 4000)) {
    const Vector x = form.waypoints_to_decision({p, p, p});
    problem->evaluate_constrained(x, g);
    double deepest = -std::numeric_limits<double>::infinity();
    for (std::size_t t = 0; t < threats().size(); ++t)
      deepest = std::max(deepest, g[static_cast<Eigen::Index>(t * (kNodes + 1) + 1)]);
    double clearance = 0;
    const bool valid = form.valid(p, &clearance);
    EXPECT_EQ(clearance, -deepest);
    const bool inside = form.workspace().contains(p);
    EXPECT_EQ(valid, inside && deepest <= 0);
    // The workspace is on the grid and above ground: no node row binds there.
    if (inside) {
      EXPECT_LE(g.tail(5 * kNodes).maxCoeff(), 0.0);
    }
    (valid ? valid_count : invalid_count) += 1;
  }
  EXPECT_GT(valid_count, 1000);
  EXPECT_GT(invalid_count, 1000);
}

TEST(SpsoPathForm, WaypointsRoundTripInTheCartesianEncoding) {
  const auto problem = make_spso({{"nodes", kNodes}});
  const PathForm& form = *problem->path_form();
  Random random(31);
  for (int trial = 0; trial < 100; ++trial) {
    Vector x(problem->dimension());
    for (Eigen::Index i = 0; i < x.size(); ++i)
      x[i] = random.uniform(problem->bounds().lower[i], problem->bounds().upper[i]);
    const std::vector<Vector> waypoints = form.decision_to_waypoints(x);
    ASSERT_EQ(waypoints.size(), static_cast<std::size_t>(kNodes));
    EXPECT_EQ(waypoints[1], Eigen::Vector3d(x[1], x[kNodes + 1], x[2 * kNodes + 1]));
    EXPECT_EQ(form.waypoints_to_decision(waypoints), x);
  }
}

// Spherical vectors, clipped or not, come back with the same nodes and the same cost; nodes on
// the map come back to rounding.
TEST(SpsoPathForm, WaypointsRoundTripInTheSphericalEncoding) {
  const auto problem = make_spso({{"nodes", kNodes}, {"encoding", "spherical"}});
  const PathForm& form = *problem->path_form();
  Random random(37);
  int finite = 0;
  for (int trial = 0; trial < 300; ++trial) {
    Vector x(problem->dimension());
    for (Eigen::Index i = 0; i < x.size(); ++i)
      x[i] = random.uniform(problem->bounds().lower[i], problem->bounds().upper[i]);
    const std::vector<Vector> waypoints = form.decision_to_waypoints(x);
    const Vector back = form.waypoints_to_decision(waypoints);
    const std::vector<Vector> again = form.decision_to_waypoints(back);
    for (int k = 0; k < kNodes; ++k)
      EXPECT_LT((again[static_cast<std::size_t>(k)] - waypoints[static_cast<std::size_t>(k)])
                    .lpNorm<Eigen::Infinity>(),
                1e-9);
    const double cost = problem->evaluate(x);
    if (std::isfinite(cost)) {
      EXPECT_NEAR(problem->evaluate(back), cost, 1e-9 * cost);
      ++finite;
    } else {
      EXPECT_EQ(problem->evaluate(back), cost);
    }
  }
  EXPECT_GT(finite, 10);
  // A detour's nodes, on the map, to steps and back; the vertical step has the centre's heading.
  const std::vector<Vector> detour = {Eigen::Vector3d(200, 300, 120),
                                      Eigen::Vector3d(200, 300, 180),
                                      Eigen::Vector3d(700, 870, 150)};
  const Vector steps = form.waypoints_to_decision(detour);
  EXPECT_DOUBLE_EQ(steps[0], std::hypot(200.0, -30.0));
  EXPECT_DOUBLE_EQ(steps[kNodes + 1], std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(steps[2 * kNodes + 1], std::atan2(700.0, 600.0));
  const std::vector<Vector> back = form.decision_to_waypoints(steps);
  for (int k = 0; k < kNodes; ++k)
    EXPECT_LT((back[static_cast<std::size_t>(k)] - detour[static_cast<std::size_t>(k)])
                  .lpNorm<Eigen::Infinity>(),
              1e-9);
}

}  // namespace
}  // namespace columba::spso::test
