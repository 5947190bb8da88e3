#pragma once
// Shared helpers of the uav_fleet tests: a crossing fleet to mutate, fleets built from JSON, a
// one-vehicle fleet over a bundled map, and points near the straight lines.

#include <memory>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

#include "bundled_maps.hpp"
#include "fleet_problem.hpp"
#include "uav_problem.hpp"

namespace columba::fleet::test {

// Flat terrain, two vehicles whose straight lines cross at (20, 20) half-way, one threat on the
// second's line, simultaneous arrival within 5 s, d = 2 km.
inline nlohmann::json crossing_fleet() {
  return nlohmann::json::parse(R"({
    "name": "cross",
    "terrain": {"alpha": 0.2, "beta": 0.3, "amplitude": 0},
    "threats": [{"x": 30, "y": 8, "radius": 2, "level": 5}],
    "weights": {"length": 0.5, "threat": 0.3, "altitude": 0.2},
    "bounds": {"half_width": 10, "z_min": 0, "z_max": 6},
    "clearance": 0.5, "penalty": 100,
    "speed": {"min": 0.04, "max": 0.1},
    "separation": 2,
    "arrival": {"mode": "simultaneous", "tolerance": 5},
    "vehicles": [
      {"name": "a", "start": [0, 0, 1], "goal": [40, 40, 1], "waypoints": 4},
      {"name": "b", "start": [0, 40, 1], "goal": [40, 0, 1], "waypoints": 4}
    ]
  })");
}

inline std::shared_ptr<const FleetModel> fleet_model_of(const nlohmann::json& scenario,
                                                        std::optional<int> samples = 24) {
  return std::make_shared<const FleetModel>(build_fleet_model(
      parse_fleet_scenario(scenario.dump(), "fleet.json"), std::nullopt, samples));
}

inline std::unique_ptr<FleetProblem> fleet_of(const nlohmann::json& scenario,
                                              std::optional<int> samples = 24) {
  return std::make_unique<FleetProblem>(fleet_model_of(scenario, samples), Selection{}, Vector());
}

// The bundled map as a fleet of one vehicle (its start, goal and W), arrival free.
inline nlohmann::json one_vehicle_fleet(const std::string& map) {
  nlohmann::json s = nlohmann::json::parse(uav::bundled_map(map));
  nlohmann::json vehicle = {
      {"name", "solo"}, {"start", s["start"]}, {"goal", s["goal"]}, {"waypoints", s["waypoints"]}};
  for (const char* key : {"start", "goal", "waypoints"}) s.erase(key);
  s["vehicles"] = nlohmann::json::array({vehicle});
  s["speed"] = {{"min", 0.03}, {"max", 0.08}};
  s["separation"] = 1;
  s["arrival"] = {{"mode", "free"}};
  return s;
}

// Each vehicle on its straight line (waypoints evenly spaced at altitude h, in order), with a
// jitter of up to `jitter` in u, v and h, at a speed drawn in its range.
inline Vector near_straight_lines(const FleetModel& m, double h, double jitter,
                                  std::mt19937_64& engine) {
  std::uniform_real_distribution<double> noise(-jitter, jitter), unit(0, 1);
  Vector x(m.dimension);
  for (int k = 0; k < m.vehicle_count(); ++k) {
    const uav::Model& v = m.vehicles[static_cast<std::size_t>(k)];
    const int w = v.waypoints, o = m.offsets[static_cast<std::size_t>(k)];
    for (int i = 0; i < w; ++i) {
      x[o + i] = v.track_length * (i + 1) / (w + 1) + noise(engine);
      x[o + w + i] = noise(engine);
      x[o + 2 * w + i] = h + noise(engine);
    }
    const SpeedRange& s = m.scenario.vehicles[static_cast<std::size_t>(k)].speed;
    x[o + 3 * w] = s.min + (s.max - s.min) * unit(engine);
  }
  return x;
}

}  // namespace columba::fleet::test
