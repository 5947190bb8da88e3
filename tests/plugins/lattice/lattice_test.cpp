// The lattice: exact on its restricted problem (the search against brute force over every path
// of a small lattice), deterministic whatever the thread count, within its budget, refused on a
// problem without a path form or without a decomposed cost (spso_uav), and on uav_path a feasible
// path that only improves level by level.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "columba/error.hpp"
#include "columba/run.hpp"
#include "search.hpp"
#include "station_grid.hpp"
#include "test_support.hpp"

namespace columba::test {
namespace {

using lattice::Node;

// A 2-D corridor from (0, 0) to (9, 0) with two waypoints; segments cost their squared length
// plus a bump near (3, 1), vertices a penalty inside a disc at (6, 0).
class Corridor final : public PathForm {
 public:
  int waypoint_count() const override { return 2; }
  Vector start() const override { return Eigen::Vector2d(0, 0); }
  Vector goal() const override { return Eigen::Vector2d(9, 0); }
  const Bounds& workspace() const override { return box_; }
  bool valid(ConstVectorRef p, double*) const override { return box_.contains(p); }
  std::vector<Vector> decision_to_waypoints(ConstVectorRef x) const override {
    return {x.head<2>(), x.tail<2>()};
  }
  Vector waypoints_to_decision(const std::vector<Vector>& w) const override {
    Vector x(4);
    x << w[0], w[1];
    return x;
  }
  bool decomposes() const override { return true; }
  double vertex_cost(ConstVectorRef p) const override {
    return (p - Eigen::Vector2d(6, 0)).norm() < 1.5 ? 5.0 : 0.0;
  }
  double segment_cost(ConstVectorRef a, ConstVectorRef b) const override {
    const Vector middle = (a + b) / 2;
    return (b - a).squaredNorm() + 4.0 * std::exp(-(middle - Eigen::Vector2d(3, 1)).squaredNorm());
  }

 private:
  Bounds box_{Eigen::Vector2d(0, -3), Eigen::Vector2d(9, 3)};
};

TEST(LatticeSearch, FindsTheCheapestPathOfTheLatticeExactly) {
  const Corridor form;
  const lattice::StationGrid grid(form);
  const std::vector<Node> nodes = grid.nodes(1, -3.0, 0.5, 13, 0, 0, 1);
  std::vector<std::vector<Node>> layers = {nodes, grid.nodes(2, -3.0, 0.5, 13, 0, 0, 1)};
  const Node start{0, 0, form.start()}, goal{0, 0, form.goal()};
  const lattice::StepBounds bounds{2.0, 0.0};
  lattice::LatticePath path;
  ASSERT_TRUE(lattice::find_path(
      form, layers, start, goal, bounds, nullptr, [](std::int64_t) { return true; },
      [] { return false; }, path));
  // Brute force over every pair of nodes whose steps keep within the bounds.
  double best = std::numeric_limits<double>::infinity();
  for (const Node& a : layers[0]) {
    for (const Node& b : layers[1]) {
      if (std::abs(a.lateral) > 2 || std::abs(b.lateral - a.lateral) > 2 ||
          std::abs(goal.lateral - b.lateral) > 2)
        continue;
      const double cost = form.vertex_cost(start.point) + form.segment_cost(start.point, a.point) +
                          form.vertex_cost(a.point) + form.segment_cost(a.point, b.point) +
                          form.vertex_cost(b.point) + form.segment_cost(b.point, goal.point) +
                          form.vertex_cost(goal.point);
      best = std::min(best, cost);
    }
  }
  EXPECT_DOUBLE_EQ(path.cost, best);
  ASSERT_EQ(path.waypoints.size(), 2u);
  const double recomputed =
      form.vertex_cost(start.point) + form.segment_cost(start.point, path.waypoints[0].point) +
      form.vertex_cost(path.waypoints[0].point) +
      form.segment_cost(path.waypoints[0].point, path.waypoints[1].point) +
      form.vertex_cost(path.waypoints[1].point) +
      form.segment_cost(path.waypoints[1].point, goal.point) + form.vertex_cost(goal.point);
  EXPECT_DOUBLE_EQ(recomputed, path.cost);
}

TEST(LatticeSearch, StopsWhenTheChargeIsRefused) {
  const Corridor form;
  const lattice::StationGrid grid(form);
  std::vector<std::vector<Node>> layers = {grid.nodes(1, -3.0, 1.0, 7, 0, 0, 1),
                                           grid.nodes(2, -3.0, 1.0, 7, 0, 0, 1)};
  lattice::LatticePath path;
  int calls = 0;
  EXPECT_FALSE(lattice::find_path(
      form, layers, {0, 0, form.start()}, {0, 0, form.goal()}, {9.0, 0.0}, nullptr,
      [&](std::int64_t) { return ++calls < 2; }, [] { return false; }, path));
  EXPECT_EQ(calls, 2);
}

TEST(LatticeSearch, StopsWhenOutOfTimeBeforeAnyStationIsCharged) {
  const Corridor form;
  const lattice::StationGrid grid(form);
  std::vector<std::vector<Node>> layers = {grid.nodes(1, -3.0, 1.0, 7, 0, 0, 1),
                                           grid.nodes(2, -3.0, 1.0, 7, 0, 0, 1)};
  lattice::LatticePath path;
  EXPECT_FALSE(lattice::find_path(
      form, layers, {0, 0, form.start()}, {0, 0, form.goal()}, {9.0, 0.0}, nullptr,
      [](std::int64_t) { return true; }, [] { return true; }, path));
  EXPECT_TRUE(path.waypoints.empty());
}

std::shared_ptr<Problem> uav(const std::string& map) {
  return bundled_registry().make_problem("uav_path", {{"map", map}});
}

Result plan(const Problem& problem, int threads, Budget budget = {}) {
  auto solver = bundled_registry().make_solver("lattice", nlohmann::json::object());
  ThreadPool pool(threads);
  RunSettings settings;
  settings.pool = &pool;
  settings.budget = budget;
  return run_solver(problem, *solver, {}, settings);
}

TEST(LatticePlugin, PlansAFeasiblePathThatImprovesLevelByLevelOnEveryThreadCount) {
  for (const std::string map : {"map1", "map2", "map3"}) {
    const auto problem = uav(map);
    const Result one = plan(*problem, 1), two = plan(*problem, 2);
    EXPECT_EQ(one.best_x, two.best_x) << map;
    EXPECT_EQ(one.evaluations, two.evaluations) << map;
    EXPECT_TRUE(problem->report(one.best_x)["feasible"].get<bool>()) << map;
    EXPECT_LT(one.best_cost, 1.25 * *problem->best_known_cost()) << map;
    ASSERT_GE(one.trace.size(), 2u);
    for (std::size_t i = 1; i < one.trace.size(); ++i)
      EXPECT_LE(one.trace[i].best_cost, one.trace[i - 1].best_cost) << map << " level " << i;
  }
}

TEST(LatticePlugin, HonoursTheEvaluationBudget) {
  const auto problem = uav("map1");
  Budget budget;
  budget.evaluations = 3000;
  const Result result = plan(*problem, 1, budget);
  EXPECT_LE(result.evaluations, 3000);
  EXPECT_EQ(result.stop_reason, StopReason::evaluations);
  EXPECT_EQ(result.best_x.size(), problem->dimension()) << "a path is returned even so";
}

void expect_refusal(const Problem& problem, const std::string& words) {
  try {
    (void)plan(problem, 1);
    FAIL() << "expected a usage error";
  } catch (const Error& e) {
    EXPECT_TRUE(e.is_usage());
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(problem.name()), std::string::npos) << e.what();
  }
}

TEST(LatticePlugin, IsRefusedOnAProblemWithoutAPathForm) {
  expect_refusal(*bundled_registry().make_problem("sphere", nlohmann::json::object()), "path form");
}

// spso_uav has a path form, but J4 (a turn angle) spans two segments: no decomposition.
TEST(LatticePlugin, IsRefusedOnAPathFormWhoseCostDoesNotDecompose) {
  const auto spso = bundled_registry().make_problem("spso_uav", nlohmann::json::object());
  ASSERT_NE(spso->path_form(), nullptr);
  expect_refusal(*spso, "a cost that decomposes into segment terms");
}

}  // namespace
}  // namespace columba::test
