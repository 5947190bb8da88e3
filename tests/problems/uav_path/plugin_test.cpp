// The uav_path plugin through the registry: options, bundled maps, scenario files, import.

#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "columba/error.hpp"
#include "columba/run.hpp"
#include "test_support.hpp"
#include "uav_test_util.hpp"

namespace columba::uav {
namespace {

using columba::test::bundled_registry;

TEST(Plugin, DefaultsToMap1WithThirtyWaypoints) {
  const auto problem = bundled_registry().make_problem("uav_path");
  EXPECT_EQ(problem->name(), "uav_path");
  EXPECT_EQ(problem->dimension(), 90);
  EXPECT_EQ(problem->best_known_cost(), 125.19533643);
  EXPECT_TRUE(problem->has_gradient());
  EXPECT_TRUE(problem->has_least_squares());
  EXPECT_FALSE(problem->may_return_infinity());
  EXPECT_EQ(problem->extra_info(), "uav_path, map1, W = 30, 3 threats");
}

TEST(Plugin, BoundsFollowTheScenario) {
  const auto problem =
      bundled_registry().make_problem("uav_path", {{"map", "map3"}, {"waypoints", 2}});
  const Bounds& b = problem->bounds();
  ASSERT_EQ(b.dimension(), 6);
  const double track = std::hypot(72.0, 85.0);
  const Vector lower = (Vector(6) << 0, 0, -40, -40, 0, 0).finished();
  const Vector upper = (Vector(6) << track, track, 40, 40, 12, 12).finished();
  EXPECT_TRUE(b.lower.isApprox(lower));
  EXPECT_TRUE(b.upper.isApprox(upper));
  EXPECT_EQ(problem->best_known_cost(), std::nullopt) << "map3's best known cost is at W = 30";
  const auto own =
      bundled_registry().make_problem("uav_path", {{"map", "map3"}, {"waypoints", 30}});
  EXPECT_EQ(own->best_known_cost(), 132.31645055);
}

TEST(Plugin, ScenarioFileOverridesTheMap) {
  columba::test::TempDir dir("uav_plugin");
  columba::test::write_file(dir / "mine.json", test::small_scenario().dump());
  const auto problem = bundled_registry().make_problem(
      "uav_path", {{"map", "map2"}, {"scenario", (dir / "mine.json").string()}});
  EXPECT_EQ(problem->dimension(), 3);
  EXPECT_EQ(problem->best_known_cost(), std::nullopt);
  EXPECT_EQ(problem->extra_info(), "uav_path, small, W = 1, 1 threats");
}

TEST(Plugin, ScenarioErrorsNameTheFile) {
  columba::test::TempDir dir("uav_plugin_error");
  auto s = test::small_scenario();
  s["threats"][0]["radius"] = -2;
  columba::test::write_file(dir / "bad.json", s.dump());
  try {
    bundled_registry().make_problem("uav_path", {{"scenario", (dir / "bad.json").string()}});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_TRUE(e.is_usage());
    const std::string message = e.what();
    EXPECT_NE(message.find("bad.json': key 'threats[0].radius': must be > 0"), std::string::npos)
        << message;
  }
}

TEST(Plugin, UnknownMapIsAUsageError) {
  EXPECT_THROW(bundled_registry().make_problem("uav_path", {{"map", "map7"}}), Error);
}

TEST(Plugin, ImportsWorldWaypoints) {
  const auto problem = bundled_registry().make_problem("uav_path", {{"waypoints", 2}});
  const Vector x = (Vector(6) << 30, 70, -5, 8, 3, 6).finished();
  const nlohmann::json r = problem->report(x);
  ASSERT_TRUE(problem->can_import());
  const Vector back = problem->import_point({{"waypoints", r["waypoints"]}});
  EXPECT_TRUE(back.isApprox(x, 1e-13)) << back.transpose();
  EXPECT_THROW(problem->import_point({{"waypoints", {{1, 2, 3}}}}), Error);
  EXPECT_THROW(problem->import_point({{"points", r["waypoints"]}}), Error);
}

TEST(Plugin, ImportKeepsTheOrderOfWaypointsThatTieOnTheTrack) {
  // Three waypoints on the bound u = L (a swarm's clamped point), flown in the given order: a
  // rounding that puts one a hair behind the one before must not re-sort them into another path.
  const auto problem = bundled_registry().make_problem("uav_path", {{"waypoints", 4}});
  const double length = problem->bounds().upper[0];
  const Vector x =
      (Vector(12) << 40, length, length, length, 5, -20, 20, -10, 4, 6, 5, 7).finished();
  const nlohmann::json report = problem->report(x);
  nlohmann::json waypoints = report["waypoints"];
  // Move the third waypoint 0.1 mm back along the track, as a mission file's rounding may.
  const double ex = report["goal"][0].get<double>() - report["start"][0].get<double>();
  const double ey = report["goal"][1].get<double>() - report["start"][1].get<double>();
  const double norm = std::hypot(ex, ey);
  waypoints[2][0] = waypoints[2][0].get<double>() - 1e-7 * ex / norm;
  waypoints[2][1] = waypoints[2][1].get<double>() - 1e-7 * ey / norm;
  const Vector back = problem->import_point({{"waypoints", waypoints}});
  EXPECT_NEAR(problem->evaluate(back), problem->evaluate(x), 1e-6 * problem->evaluate(x));
}

TEST(Plugin, ReportsTheWorldTheFiguresDraw) {
  const auto problem = bundled_registry().make_problem("uav_path", {{"map", "map2"}});
  const Vector x = test::straight_line(test::bundled_model("map2"), 2);
  const nlohmann::json world = problem->report(x)["world"];
  // The terrain as heights on a grid that covers the threats, sampled from map2's own terrain
  // (docs/spec.md §2.1 with α = 0.21, β = 0.27, A = 2), heights and grid points to 0.1 m.
  const auto& grid = world["terrain_grid"];
  ASSERT_EQ(grid["x"].size(), 61u);
  ASSERT_EQ(grid["y"].size(), 61u);
  ASSERT_EQ(grid["z"].size(), 61u);
  EXPECT_LT(grid["x"].front().get<double>(), 18.0);
  EXPECT_GT(grid["y"].back().get<double>(), 105.0);
  for (const std::size_t i : {0u, 17u, 60u})
    for (const std::size_t j : {0u, 33u, 60u}) {
      const double gx = grid["x"][i].get<double>(), gy = grid["y"][j].get<double>();
      const double r = std::hypot(gx, gy);
      const double z = 2.0 * std::abs(std::sin(gx / 5 + 1) + std::sin(gy / 5) + std::cos(0.21 * r) +
                                      std::sin(0.27 * r));
      EXPECT_NEAR(grid["z"][j][i].get<double>(), z, 2e-4) << "at (" << gx << ", " << gy << ")";
    }
  EXPECT_FALSE(world.contains("terrain"));
  ASSERT_EQ(world["threats"].size(), 5u);
  EXPECT_EQ(world["threats"][2],
            nlohmann::json({{"x", 62.0}, {"y", 66.0}, {"radius", 10.0}, {"level", 60000.0}}));
  EXPECT_EQ(world["start"], nlohmann::json({18.0, 20.0, 2.0}));
  EXPECT_EQ(world["goal"], nlohmann::json({90.0, 105.0, 2.0}));
  EXPECT_EQ(world["name"], "map2");  // the scenario's own, which `columba view` shows
  EXPECT_FALSE(world["description"].get<std::string>().empty());
}

// What `columba run --problem uav_path --problem-opt map=map1 --solver pso --seed 1` does: PSO
// with its paper defaults (N = 150, 200 iterations) finds a feasible path on map1.
TEST(Plugin, PsoWithDefaultsFindsAFeasiblePathOnMap1) {
  const auto problem = bundled_registry().make_problem("uav_path", {{"map", "map1"}});
  const auto solver = bundled_registry().make_solver("pso");
  RunSettings settings;
  settings.seed = 1;
  const Result result = run_solver(*problem, *solver, {}, settings);
  const nlohmann::json r = problem->report(result.best_x);
  EXPECT_EQ(r["feasible"], true) << r.dump();
  EXPECT_EQ(r["cost"].get<double>(), result.best_cost);
  EXPECT_GE(result.best_cost, *problem->best_known_cost() * (1 - 1e-9));
  RecordProperty("cost", std::to_string(result.best_cost));
}

TEST(Plugin, EvaluateIsPureAcrossCallsAndThreads) {
  const auto problem = bundled_registry().make_problem("uav_path", {{"map", "map3"}});
  const Vector x = test::straight_line(test::bundled_model("map3"), 5);
  const double first = problem->evaluate(x);
  double from_thread = 0;
  std::thread([&] { from_thread = problem->evaluate(x); }).join();
  EXPECT_EQ(first, from_thread);
  EXPECT_EQ(first, problem->evaluate(x));
}

}  // namespace
}  // namespace columba::uav
