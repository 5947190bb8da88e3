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
#include "corridors.hpp"
#include "passages.hpp"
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

lattice::SearchControl unlimited() {
  lattice::SearchControl control;
  control.charge = [](std::int64_t) { return true; };
  control.out_of_time = [] { return false; };
  return control;
}

TEST(LatticeSearch, FindsTheCheapestPathOfTheLatticeExactly) {
  const Corridor form;
  const lattice::StationGrid grid(form);
  const std::vector<Node> nodes = grid.nodes(1, -3.0, 0.5, 13, 0, 0, 1);
  std::vector<std::vector<Node>> layers = {nodes, grid.nodes(2, -3.0, 0.5, 13, 0, 0, 1)};
  const Node start{0, 0, form.start()}, goal{0, 0, form.goal()};
  const lattice::StepBounds bounds{2.0, 0.0};
  lattice::LatticePath path;
  ASSERT_TRUE(lattice::find_path(form, layers, start, goal, bounds, unlimited(), path));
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
  lattice::SearchControl control = unlimited();
  control.charge = [&](std::int64_t) { return ++calls < 2; };
  EXPECT_FALSE(lattice::find_path(form, layers, {0, 0, form.start()}, {0, 0, form.goal()},
                                  {9.0, 0.0}, control, path));
  EXPECT_EQ(calls, 2);
}

TEST(LatticeSearch, StopsWhenOutOfTimeBeforeAnyStationIsCharged) {
  const Corridor form;
  const lattice::StationGrid grid(form);
  std::vector<std::vector<Node>> layers = {grid.nodes(1, -3.0, 1.0, 7, 0, 0, 1),
                                           grid.nodes(2, -3.0, 1.0, 7, 0, 0, 1)};
  lattice::LatticePath path;
  lattice::SearchControl control = unlimited();
  control.out_of_time = [] { return true; };
  EXPECT_FALSE(lattice::find_path(form, layers, {0, 0, form.start()}, {0, 0, form.goal()},
                                  {9.0, 0.0}, control, path));
  EXPECT_TRUE(path.waypoints.empty());
}

// A 2-D world from (0, 0) to (12, 0) over five stations (spacing 2): a disc of radius 1.5 at
// (6, 0.4) that the straight line crosses, and a wall across x = 9 with one gap of width 0.3
// centred at y = −1.35, narrower than any grid cell used below. Segments cost their squared
// length plus 1000 per unit of their length inside an obstacle (sampled), so only a path through
// the gap and past one side of the disc is clean.
class DiscAndWall final : public PathForm {
 public:
  int waypoint_count() const override { return 5; }
  Vector start() const override { return Eigen::Vector2d(0, 0); }
  Vector goal() const override { return Eigen::Vector2d(12, 0); }
  const Bounds& workspace() const override { return box_; }
  bool valid(ConstVectorRef p, double*) const override { return box_.contains(p) && !blocked(p); }
  std::vector<Vector> decision_to_waypoints(ConstVectorRef x) const override {
    std::vector<Vector> w;
    for (int i = 0; i < 5; ++i) w.push_back(x.segment<2>(2 * i));
    return w;
  }
  Vector waypoints_to_decision(const std::vector<Vector>& w) const override {
    Vector x(10);
    for (int i = 0; i < 5; ++i) x.segment<2>(2 * i) = w[static_cast<std::size_t>(i)];
    return x;
  }
  bool decomposes() const override { return true; }
  double vertex_cost(ConstVectorRef) const override { return 0.0; }
  double segment_cost(ConstVectorRef a, ConstVectorRef b) const override {
    double inside = 0;
    for (int k = 0; k <= 100; ++k) inside += blocked(a + (b - a) * (k / 100.0)) ? 1.0 : 0.0;
    return (b - a).squaredNorm() + 1000.0 * (b - a).norm() * inside / 101.0;
  }
  static bool blocked(ConstVectorRef p) {
    const bool in_disc = (p - Eigen::Vector2d(6, 0.4)).norm() < 1.5;
    const bool in_wall = std::abs(p[0] - 9) < 0.5 && std::abs(p[1] + 1.35) > 0.15;
    return in_disc || in_wall;
  }

 private:
  Bounds box_{Eigen::Vector2d(0, -4), Eigen::Vector2d(12, 4)};
};

// Every path of the level whose waypoints lie in the given layers: the brute force.
double cheapest_path(const PathForm& form, const std::vector<std::vector<Node>>& layers,
                     const std::function<bool(const std::vector<const Node*>&)>& accept) {
  double best = std::numeric_limits<double>::infinity();
  std::vector<const Node*> chosen(layers.size());
  std::function<void(std::size_t, Vector, double)> visit = [&](std::size_t s, Vector at,
                                                               double cost) {
    if (cost >= best) return;
    if (s == layers.size()) {
      cost += form.segment_cost(at, form.goal());
      if (cost < best && accept(chosen)) best = cost;
      return;
    }
    for (const Node& node : layers[s]) {
      chosen[s] = &node;
      visit(s + 1, node.point, cost + form.segment_cost(at, node.point));
    }
  };
  visit(0, form.start(), 0.0);
  return best;
}

std::vector<std::vector<Node>> coarse_layers(const lattice::StationGrid& grid, double dl) {
  std::vector<std::vector<Node>> layers;
  for (int s = 1; s <= grid.stations(); ++s)
    layers.push_back(grid.nodes(s, -4.0, dl, static_cast<int>(8.0 / dl) + 1, 0, 0, 1));
  return layers;
}

TEST(LatticePassages, AddANodeInAGapNarrowerThanAGridCellAndNoneElsewhere) {
  const DiscAndWall form;
  const lattice::StationGrid grid(form);
  const lattice::Passages passages(grid, {800, 1, 4}, nullptr, [] { return false; });
  ASSERT_TRUE(passages.complete());
  std::vector<std::vector<Node>> layers = coarse_layers(grid, 1.0);
  // Station 4 (x = 8) and 5 (x = 10) are the ones whose neighbouring lines cross the wall.
  for (int s = 1; s <= 5; ++s) {
    const std::vector<Node> missed =
        passages.missed(s, 2.0, layers[static_cast<std::size_t>(s - 1)]);
    if (s == 4 || s == 5) {
      ASSERT_EQ(missed.size(), 1u) << "station " << s;
      EXPECT_NEAR(missed.front().lateral, -1.35, 0.01) << "station " << s;
    } else {
      EXPECT_TRUE(missed.empty()) << "station " << s;
    }
  }
}

TEST(LatticePassages, TellApartTheTwoSidesOfAnObstacleAndTheGapsOfAWall) {
  const DiscAndWall form;
  const lattice::StationGrid grid(form);
  const lattice::Passages passages(grid, {800, 1, 4}, nullptr, [] { return false; });
  // Station 3 lies at x = 6, through the disc: its line has a run on either side.
  const Node left{2.5, 0, grid.point(3, 2.5, 0)}, right{-2.5, 0, grid.point(3, -2.5, 0)};
  EXPECT_NE(passages.component(3, left), passages.component(3, right));
  EXPECT_EQ(passages.component(3, {3.5, 0, grid.point(3, 3.5, 0)}), passages.component(3, left));
  EXPECT_EQ(passages.component(3, {0.4, 0, grid.point(3, 0.4, 0)}), -1) << "inside the disc";
}

// The corridor search keeps the cheapest path of each side of the disc: the first is the level's
// cheapest path, the second the cheapest of those past the other side (both by brute force).
TEST(LatticeCorridors, KeepTheCheapestPathOfEachSideOfTheDiscExactly) {
  const DiscAndWall form;
  const lattice::StationGrid grid(form);
  const lattice::Passages passages(grid, {800, 1, 4}, nullptr, [] { return false; });
  std::vector<std::vector<Node>> layers = coarse_layers(grid, 0.5);
  for (int s = 1; s <= 5; ++s) {
    auto& layer = layers[static_cast<std::size_t>(s - 1)];
    const std::vector<Node> missed = passages.missed(s, 1.0, layer);
    layer.insert(layer.end(), missed.begin(), missed.end());
  }
  const Node start{0, 0, form.start()}, goal{0, 0, form.goal()};
  const lattice::StepBounds bounds{4.0, 0.0};
  const auto corridors = lattice::best_corridors(form, layers, start, goal, bounds, unlimited(),
                                                 passages, {100.0, 100.0}, 4);
  ASSERT_EQ(corridors.size(), 2u) << "two sides of the disc, one gap in the wall";
  lattice::LatticePath cheapest;
  ASSERT_TRUE(lattice::find_path(form, layers, start, goal, bounds, unlimited(), cheapest));
  EXPECT_NEAR(corridors[0].path.cost, cheapest.cost, 1e-9 * cheapest.cost);
  const bool first_left = corridors[0].path.waypoints[2].lateral > 0.4;
  EXPECT_NE(corridors[1].path.waypoints[2].lateral > 0.4, first_left);
  const double other_side = cheapest_path(
      form, layers, [&](const auto& chosen) { return (chosen[2]->lateral > 0.4) != first_left; });
  EXPECT_NEAR(corridors[1].path.cost, other_side, 1e-9 * other_side);
  EXPECT_LT(corridors[0].path.cost, 200.0) << "through the gap, clear of everything";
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
