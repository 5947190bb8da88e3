#pragma once
// Shared helpers of the uav_path tests: a small scenario to mutate, models built from JSON, and
// the straight-line decision vector.

#include <nlohmann/json.hpp>
#include <random>
#include <string>

#include "bundled_maps.hpp"
#include "columba/types.hpp"
#include "model.hpp"
#include "scenario.hpp"
#include "test_support.hpp"

namespace columba::uav::test {

// Flat terrain (amplitude 0), start (0, 0, 2), goal (10, 0, 2), one threat off the track.
inline nlohmann::json small_scenario() {
  return nlohmann::json::parse(R"({
    "name": "small", "start": [0, 0, 2], "goal": [10, 0, 2],
    "terrain": {"alpha": 0.2, "beta": 0.3, "amplitude": 0},
    "threats": [{"x": 5, "y": 3, "radius": 1, "level": 2}],
    "weights": {"length": 0.5, "threat": 0.3, "altitude": 0.2},
    "waypoints": 1,
    "bounds": {"half_width": 5, "z_min": 0, "z_max": 10},
    "clearance": 0.5, "penalty": 100
  })");
}

inline Model model_of(const nlohmann::json& scenario, const std::filesystem::path& base_dir = {}) {
  return build_model(parse_scenario(scenario.dump(), "test.json", base_dir), std::nullopt);
}

// Scenarios by name: a bundled map, or "suite/NAME" the scenario NAME of the generated suite
// (problems/uav_path/suite; its raster scenarios check whole segments), whose raster paths are
// relative to scenario_dir().
inline bool in_suite(const std::string& name) { return name.rfind("suite/", 0) == 0; }
inline std::filesystem::path scenario_dir(const std::string& name) {
  if (!in_suite(name)) return {};
  return columba::test::source_dir() / "problems" / "uav_path" / "suite" / "scenarios";
}
inline nlohmann::json scenario_json(const std::string& name) {
  if (!in_suite(name)) return nlohmann::json::parse(bundled_map(name));
  const auto file = scenario_dir(name) / (name.substr(6) + ".json");
  return nlohmann::json::parse(read_text_file(file, "scenario"));
}

inline Model bundled_model(const std::string& name) {
  return model_of(scenario_json(name), scenario_dir(name));
}

inline Model scenario_with_waypoints(const std::string& name, int waypoints) {
  auto s = scenario_json(name);
  s["waypoints"] = waypoints;
  return model_of(s, scenario_dir(name));
}

// All waypoints on the segment start → goal, evenly spaced, at altitude h.
inline Vector straight_line(const Model& m, double h) {
  const int w = m.waypoints;
  Vector x(3 * w);
  for (int i = 0; i < w; ++i) {
    x[i] = m.track_length * (i + 1) / (w + 1);
    x[w + i] = 0;
    x[2 * w + i] = h;
  }
  return x;
}

// A decision vector drawn uniformly in the bounds (waypoints in any order).
inline Vector random_point(const Model& m, std::mt19937_64& engine) {
  std::uniform_real_distribution<double> u(0, m.track_length),
      v(-m.scenario.half_width, m.scenario.half_width);
  std::uniform_real_distribution<double> h(m.scenario.z_min, m.scenario.z_max);
  Vector x(m.dimension());
  for (int i = 0; i < m.waypoints; ++i) {
    x[i] = u(engine);
    x[m.waypoints + i] = v(engine);
    x[2 * m.waypoints + i] = h(engine);
  }
  return x;
}

// Central difference of f along coordinate i, with the step as represented in floating point.
template <class F>
double central_difference(F&& f, Vector x, int i) {
  const double x0 = x[i], step = 1e-6;
  x[i] = x0 + step;
  const double plus = f(x), upper = x[i];
  x[i] = x0 - step;
  const double minus = f(x), lower = x[i];
  return (plus - minus) / (upper - lower);
}

}  // namespace columba::uav::test
