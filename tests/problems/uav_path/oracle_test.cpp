// The cost against an independent oracle: docs/spec.md §2.2–2.3 written out the plain way (glibc
// sin and cos, std::stable_sort, one loop per check point and threat, no workspace), on the
// bundled maps and on scenarios the project has not seen, at sizes either side of every
// threshold of the fast code (the W ≤ 64 counting sort, the blocks of the vector loops).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include "cost.hpp"
#include "gradient.hpp"
#include "uav_test_util.hpp"

namespace columba::uav {
namespace {

struct P3 {
  double x, y, z;
};

double oracle_ground(const Scenario& s, double x, double y) {
  const auto& t = std::get<AnalyticTerrainSpec>(s.terrain);
  const double r = std::sqrt(x * x + y * y);
  return t.amplitude * std::abs(std::sin(x / 5 + 1) + std::sin(y / 5) + std::cos(t.alpha * r) +
                                std::sin(t.beta * r));
}

// J of docs/spec.md §2.3 at x (3W entries), from the scenario alone.
double oracle_cost(const Scenario& s, int w, const double* x) {
  const double ex0 = s.goal.x - s.start.x, ey0 = s.goal.y - s.start.y;
  const double len = std::hypot(ex0, ey0), ex = ex0 / len, ey = ey0 / len;
  std::vector<int> order(static_cast<std::size_t>(w));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [x](int a, int b) { return x[a] < x[b]; });
  std::vector<P3> path{{s.start.x, s.start.y, s.start.z}};
  for (int q : order) {
    path.push_back({s.start.x + x[q] * ex - x[w + q] * ey, s.start.y + x[q] * ey + x[w + q] * ex,
                    x[2 * w + q]});
  }
  path.push_back({s.goal.x, s.goal.y, s.goal.z});

  const auto floored_distance = [](const Threat& t, const P3& p) {
    return std::max(std::hypot(p.x - t.x, p.y - t.y), 1e-6);
  };
  double violation = 0;
  const auto check = [&](const P3& p) {
    violation += std::max(0.0, oracle_ground(s, p.x, p.y) + s.clearance - p.z);
    for (const Threat& t : s.threats) violation += std::max(0.0, t.radius - floored_distance(t, p));
  };
  for (const P3& p : path) check(p);
  double length = 0, threat = 0, altitude = 0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const P3 a = path[i - 1], b = path[i];
    const double l = std::sqrt((b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y) +
                               (b.z - a.z) * (b.z - a.z));
    length += l * l;
    altitude += (a.z + b.z) / 2;
    for (double f : {0.1, 0.3, 0.5, 0.7, 0.9}) {
      const P3 p{a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), a.z + f * (b.z - a.z)};
      check(p);
      for (const Threat& t : s.threats)
        threat += l / 5 * t.level / std::pow(floored_distance(t, p), 4);
    }
  }
  return s.weight_length * length + s.weight_threat * threat + s.weight_altitude * altitude +
         s.penalty * violation;
}

// A scenario the project has not seen: a random start and goal, 0 to 20 random threats anywhere
// (some over the track, some overlapping), random weights, terrain and clearance.
nlohmann::json random_scenario(std::mt19937_64& engine) {
  std::uniform_real_distribution<double> coordinate(-50, 150), unit(0, 1);
  nlohmann::json s = test::small_scenario();
  const double sx = coordinate(engine), sy = coordinate(engine);
  const double angle = 6.283185307179586 * unit(engine), distance = 20 + 100 * unit(engine);
  s["start"] = {sx, sy, 30};
  s["goal"] = {sx + distance * std::cos(angle), sy + distance * std::sin(angle), 30};
  s["terrain"] = {{"alpha", unit(engine)}, {"beta", unit(engine)}, {"amplitude", 3 * unit(engine)}};
  const double c1 = 0.05 + unit(engine), c2 = 0.05 + unit(engine), c3 = 0.05 + unit(engine);
  s["weights"] = {{"length", c1 / (c1 + c2 + c3)},
                  {"threat", c2 / (c1 + c2 + c3)},
                  {"altitude", 1 - c1 / (c1 + c2 + c3) - c2 / (c1 + c2 + c3)}};
  s["bounds"] = {{"half_width", 5 + 40 * unit(engine)}, {"z_min", 0}, {"z_max", 12}};
  s["clearance"] = unit(engine);
  s["penalty"] = 1 + 1e4 * unit(engine);
  s["threats"] = nlohmann::json::array();
  const int threats = std::uniform_int_distribution<int>(0, 20)(engine);
  while (static_cast<int>(s["threats"].size()) < threats) {
    const double tx =
        sx + (unit(engine) * 1.4 - 0.2) * distance * std::cos(angle) + (unit(engine) - 0.5) * 40;
    const double ty =
        sy + (unit(engine) * 1.4 - 0.2) * distance * std::sin(angle) + (unit(engine) - 0.5) * 40;
    const double radius = 0.5 + 10 * unit(engine);
    // Start and goal must lie outside every threat (build_model refuses them otherwise).
    if (std::hypot(tx - sx, ty - sy) <= radius) continue;
    const auto& g = s["goal"];
    if (std::hypot(tx - g[0].get<double>(), ty - g[1].get<double>()) <= radius) continue;
    s["threats"].push_back(
        {{"x", tx}, {"y", ty}, {"radius", radius}, {"level", 1e5 * unit(engine)}});
  }
  return s;
}

void expect_matches_oracle(const Model& m, const Vector& x, const std::string& where) {
  const double expected = oracle_cost(m.scenario, m.waypoints, x.data());
  const double got = cost(m, x.data());
  // The sums run in another order and sin/cos are within 2 ulp of glibc's: a few ulp of J per
  // term, far below any difference between two paths a solver would tell apart.
  EXPECT_NEAR(got, expected, 1e-12 * std::abs(expected)) << where;
  Vector gradient(m.dimension());
  EXPECT_EQ(cost_and_gradient(m, x.data(), gradient.data()), got) << where;
}

TEST(Oracle, BundledMapsAtRandomPointsAndStraightLines) {
  std::mt19937_64 engine(41);
  for (const std::string& name : bundled_map_names()) {
    for (int w : {1, 5, 30, 63, 64, 65, 200}) {
      const Model m = build_model(parse_scenario(bundled_map(name), name), w);
      for (int trial = 0; trial < 10; ++trial) {
        expect_matches_oracle(
            m, test::random_point(m, engine),
            name + ", W = " + std::to_string(w) + ", trial " + std::to_string(trial));
      }
      expect_matches_oracle(m, test::straight_line(m, 2), name + ", straight line");
    }
  }
}

TEST(Oracle, UnseenScenarios) {
  std::mt19937_64 engine(43);
  for (int scenario = 0; scenario < 40; ++scenario) {
    const nlohmann::json s = random_scenario(engine);
    const int w = std::uniform_int_distribution<int>(1, 120)(engine);
    const Model m = build_model(parse_scenario(s.dump(), "unseen.json"), w);
    for (int trial = 0; trial < 5; ++trial) {
      expect_matches_oracle(
          m, test::random_point(m, engine),
          "scenario " + std::to_string(scenario) + " " + s.dump() + ", W = " + std::to_string(w));
    }
  }
}

// Waypoints well outside the bounds and on a threat's axis: the floors and the hinges.
TEST(Oracle, PointsOutsideTheBoundsAndOnAThreatAxis) {
  const Model m = test::bundled_model("map3");
  std::mt19937_64 engine(47);
  for (int trial = 0; trial < 20; ++trial) {
    Vector x = test::random_point(m, engine);
    x *= 3.0;
    x.array() -= 40.0;
    expect_matches_oracle(m, x, "scaled, trial " + std::to_string(trial));
  }
  // Waypoint 0 exactly on the axis of threats[1] (40, 48).
  Vector x = test::straight_line(m, 5);
  double u = 0, v = 0;
  const double dx = 40 - m.start.x, dy = 48 - m.start.y;
  u = dx * m.ex + dy * m.ey;
  v = dx * m.nx + dy * m.ny;
  x[0] = u;
  x[m.waypoints] = v;
  expect_matches_oracle(m, x, "on the axis");
}

}  // namespace
}  // namespace columba::uav
