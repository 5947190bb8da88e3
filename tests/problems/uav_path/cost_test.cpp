// The cost of docs/spec.md §2.3 on hand-worked scenarios, the bundled maps' straight lines, and the
// report's terms.

#include "cost.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "report.hpp"
#include "uav_test_util.hpp"

namespace columba::uav {
namespace {

// Σ_s 1/d⁴ over the samples of either segment of the small scenario's path (0,0) → (5,0) → (10,0):
// the samples sit at x = 0.5, 1.5, ..., 4.5 (mirrored on the second segment), and the threat at
// (5, 3), so d² = (x − 5)² + 9.
double small_inverse_fourth_sum() {
  double sum = 0;
  for (double d2 : {29.25, 21.25, 15.25, 11.25, 9.25}) sum += 1 / (d2 * d2);
  return sum;
}

TEST(Cost, OneWaypointOneThreatFeasible) {
  const Model m = test::model_of(test::small_scenario());
  const double x[3] = {5, 0, 2};  // the waypoint (5, 0, 2): a level, straight path
  const double length = 25 + 25;
  const double altitude = 2 + 2;
  const double threat = 2 * (5.0 / 5) * 2 * small_inverse_fourth_sum();  // 2 segments, level 2
  Workspace& ws = thread_workspace(m);
  const CostTerms t = forward(m, x, ws, false);
  EXPECT_NEAR(t.length, length, 1e-12);
  EXPECT_NEAR(t.altitude, altitude, 1e-12);
  EXPECT_NEAR(t.threat, threat, 1e-15);
  EXPECT_EQ(t.violation, 0);
  EXPECT_NEAR(cost(m, x), 0.5 * length + 0.3 * threat + 0.2 * altitude, 1e-12);
}

TEST(Cost, OneWaypointWithTerrainAndThreatViolations) {
  auto s = test::small_scenario();
  s["clearance"] = 1.5;
  s["threats"][0]["radius"] = 4;
  const Model m = test::model_of(s);
  const double x[3] = {5, 0, 1};  // dips to z = 1 between start and goal at z = 2
  // Terrain (flat, z_g = 0): 1.5 − z at P_1 (0.5) and at the samples at z = 1.3 and 1.1 on each
  // segment.
  const double terrain = 0.5 + 2 * (0.2 + 0.4);
  // Threat radius 4 at (5, 3): P_1 at d = 3, and the samples with d² = 15.25, 11.25, 9.25.
  const double inside = 1 + 2 * (12 - std::sqrt(15.25) - std::sqrt(11.25) - std::sqrt(9.25));
  const double l = std::sqrt(26.0);
  const double length = 2 * 26;
  const double altitude = 2 * 1.5;
  const double threat = 2 * (l / 5) * 2 * small_inverse_fourth_sum();
  Workspace& ws = thread_workspace(m);
  const CostTerms t = forward(m, x, ws, false);
  EXPECT_NEAR(t.violation, terrain + inside, 1e-12);
  EXPECT_NEAR(t.threat, threat, 1e-15);
  EXPECT_NEAR(cost(m, x), 0.5 * length + 0.3 * threat + 0.2 * altitude + 100 * (terrain + inside),
              1e-10);

  const nlohmann::json r = report(m, x);
  EXPECT_EQ(r["feasible"], false);
  EXPECT_NEAR(r["path_length"].get<double>(), 2 * l, 1e-12);
  EXPECT_NEAR(r["min_clearance"].get<double>(), 1, 1e-12);
  EXPECT_NEAR(r["max_climb_deg"].get<double>(), std::atan2(1, 5) * 180 / std::numbers::pi, 1e-12);
  EXPECT_NEAR(r["max_turn_deg"].get<double>(), 0, 1e-12);
  EXPECT_NEAR(r["mean_turn_deg"].get<double>(), 0, 1e-12);
}

TEST(Cost, ThreatDistanceIsFlooredAtOneMicrometre) {
  auto s = test::small_scenario();
  s["threats"] = {{{"x", 4.5}, {"y", 0}, {"radius", 0.1}, {"level", 1e-20}}};
  const Model m = test::model_of(s);
  const double x[3] = {5, 0, 2};  // the sample at 0.9 of segment 1 is on the threat's axis
  Workspace& ws = thread_workspace(m);
  const CostTerms t = forward(m, x, ws, false);
  EXPECT_NEAR(t.threat, 1e-20 * 1e24, 1e-6 * 1e4);
  EXPECT_DOUBLE_EQ(t.violation, 0.1 - 1e-6);
}

TEST(Cost, ReportGivesTurnAnglesAndThePath) {
  const Model m = test::model_of(test::small_scenario());
  const double x[3] = {5, 5, 4};
  const nlohmann::json r = report(m, x);
  EXPECT_NEAR(r["max_turn_deg"].get<double>(), 90, 1e-12);
  EXPECT_EQ(r["start"], nlohmann::json::array({0, 0, 2}));
  EXPECT_EQ(r["goal"], nlohmann::json::array({10, 0, 2}));
  ASSERT_EQ(r["waypoints"].size(), 1u);
  EXPECT_NEAR(r["waypoints"][0][0].get<double>(), 5, 1e-15);
  EXPECT_NEAR(r["waypoints"][0][1].get<double>(), 5, 1e-15);
  EXPECT_EQ(r["waypoints"][0][2].get<double>(), 4);
}

// Two waypoints, worked by hand: (0,0) -> (5,0) -> (5,5) -> (10,0) turns 90 degrees at (5,0),
// from east to north, and 135 degrees at (5,5), from north to south-east: mean 112.5, max 135.
TEST(Cost, ReportGivesTheMeanTurnOverTheWaypoints) {
  auto s = test::small_scenario();
  s["waypoints"] = 2;
  const Model m = test::model_of(s);
  const double x[6] = {5, 5, 0, 5, 2, 2};  // track positions, lateral offsets, altitudes
  const nlohmann::json r = report(m, x);
  EXPECT_NEAR(r["max_turn_deg"].get<double>(), 135, 1e-12);
  EXPECT_NEAR(r["mean_turn_deg"].get<double>(), 112.5, 1e-12);
}

TEST(Cost, StraightLineIsInfeasibleOnEveryBundledMap) {
  for (const std::string& name : bundled_map_names()) {
    const Model m = test::bundled_model(name);
    const Vector x = test::straight_line(m, 2);
    const nlohmann::json r = report(m, x.data());
    EXPECT_EQ(r["feasible"], false) << name;
    EXPECT_GT(r["violation"].get<double>(), 0) << name;
  }
}

TEST(Cost, ReportTermsRecombineToTheCost) {
  std::mt19937_64 engine(7);
  for (const std::string& name : bundled_map_names()) {
    const Model m = test::bundled_model(name);
    std::uniform_real_distribution<double> u(0, m.track_length), v(-40, 40), h(0, 12);
    for (int trial = 0; trial < 20; ++trial) {
      Vector x(m.dimension());
      for (int i = 0; i < m.waypoints; ++i) {
        x[i] = u(engine);
        x[m.waypoints + i] = v(engine);
        x[2 * m.waypoints + i] = h(engine);
      }
      const nlohmann::json r = report(m, x.data());
      const double recombined = m.c_length * r["length_cost"].get<double>() +
                                m.c_threat * r["threat_cost"].get<double>() +
                                m.c_altitude * r["altitude_cost"].get<double>() +
                                m.penalty * r["violation"].get<double>();
      EXPECT_NEAR(recombined, r["cost"].get<double>(), 1e-12 * r["cost"].get<double>()) << name;
      EXPECT_EQ(r["cost"].get<double>(), cost(m, x.data())) << name;
      EXPECT_EQ(r["waypoints"].size(), static_cast<std::size_t>(m.waypoints));
    }
  }
}

}  // namespace
}  // namespace columba::uav
