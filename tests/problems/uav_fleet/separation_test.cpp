// Separation and arrival against a brute-force check: each vehicle's polyline rebuilt from the
// report (start, waypoints, goal), flown at its speed from t = 0 and landed at its goal, sampled
// at the common times t_m = (m/M)·min(T_i, T_j), m = 1..M, by a walk along its segments.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fleet_test_util.hpp"

namespace columba::fleet {
namespace {

struct Flight {
  std::vector<Eigen::Vector3d> vertices;
  double speed = 0, length = 0;
};

Eigen::Vector3d point(const nlohmann::json& p) {
  return Eigen::Vector3d(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
}

Flight flight_of(const nlohmann::json& vehicle) {
  Flight f;
  f.vertices.push_back(point(vehicle["start"]));
  for (const auto& w : vehicle["waypoints"]) f.vertices.push_back(point(w));
  f.vertices.push_back(point(vehicle["goal"]));
  for (std::size_t i = 1; i < f.vertices.size(); ++i)
    f.length += (f.vertices[i] - f.vertices[i - 1]).norm();
  f.speed = vehicle["speed"];
  return f;
}

Eigen::Vector3d position(const Flight& f, double t) {
  double left = std::min(f.speed * t, f.length);
  for (std::size_t i = 1; i < f.vertices.size(); ++i) {
    const double l = (f.vertices[i] - f.vertices[i - 1]).norm();
    if (left <= l && l > 0)
      return f.vertices[i - 1] + (left / l) * (f.vertices[i] - f.vertices[i - 1]);
    left -= l;
  }
  return f.vertices.back();
}

TEST(FleetSeparation, MinimumAndSpreadAreTheBruteForceOnes) {
  nlohmann::json s = test::crossing_fleet();
  s["vehicles"].push_back(
      {{"name", "c"}, {"start", {0, 20, 2}}, {"goal", {40, 22, 2}}, {"waypoints", 3}});
  const int samples = 40;
  const auto fleet = test::fleet_of(s, samples);
  std::mt19937_64 engine(3);
  for (int trial = 0; trial < 5; ++trial) {
    const Vector x = test::near_straight_lines(*fleet->model(), 2, 3, engine);
    const nlohmann::json report = fleet->report(x);
    std::vector<Flight> flights;
    for (const auto& v : report["vehicles"]) flights.push_back(flight_of(v));
    double closest = INFINITY, violation = 0, first = INFINITY, last = -INFINITY, late = 0;
    for (std::size_t i = 0; i < flights.size(); ++i) {
      const double ti = flights[i].length / flights[i].speed;
      first = std::min(first, ti);
      last = std::max(last, ti);
      for (std::size_t j = i + 1; j < flights.size(); ++j) {
        const double tj = flights[j].length / flights[j].speed;
        late += std::max(std::abs(ti - tj) - 5, 0.0);
        for (int m = 1; m <= samples; ++m) {
          const double t = static_cast<double>(m) / samples * std::min(ti, tj);
          const double d = (position(flights[i], t) - position(flights[j], t)).norm();
          closest = std::min(closest, d);
          violation += std::max(2 - d, 0.0);
        }
      }
    }
    EXPECT_NEAR(report["min_separation"].get<double>(), closest, 1e-9);
    EXPECT_EQ(report["separation"].get<double>(), 2.0);  // the scenario's d
    EXPECT_NEAR(report["separation_violation"].get<double>(), violation, 1e-8);
    EXPECT_NEAR(report["arrival_spread"].get<double>(), last - first, 1e-9);
    EXPECT_NEAR(report["arrival_violation"].get<double>(), late, 1e-8);
    EXPECT_EQ(report["feasible"].get<bool>(), violation == 0 && late == 0 &&
                                                  report["vehicles"][0]["feasible"].get<bool>() &&
                                                  report["vehicles"][1]["feasible"].get<bool>() &&
                                                  report["vehicles"][2]["feasible"].get<bool>());
  }
}

}  // namespace
}  // namespace columba::fleet
