#pragma once
// What the mission tests share: the two example scenarios placed on the Earth as problems, a
// path through each, and the external tools found at configure time.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "columba/mission/mission.hpp"
#include "scenario.hpp"
#include "test_support.hpp"
#include "uav_problem.hpp"

namespace columba::mission::test {

using columba::test::source_dir;

inline uav::UavPathProblem example_problem(const std::string& name) {
  const auto file = source_dir() / "examples/missions" / (name + ".json");
  return uav::UavPathProblem(uav::build_model(uav::load_scenario_file(file), std::nullopt), true);
}

// A path that is not a straight line: waypoints spread along the track, weaving across it, at
// altitudes that climb and fall (all inside the bounds).
inline Vector weaving_path(const uav::UavPathProblem& problem) {
  const uav::Model& m = problem.model();
  const int w = m.waypoints;
  Vector x(3 * w);
  for (int i = 0; i < w; ++i) {
    const double s = (i + 1.0) / (w + 1);
    x[i] = s * m.track_length;
    x[w + i] = 0.3 * m.scenario.half_width * std::sin(7.0 * s);
    x[2 * w + i] =
        m.scenario.z_min + (m.scenario.z_max - m.scenario.z_min) * (0.6 + 0.2 * std::cos(5 * s));
  }
  return x;
}

// The report's vertices, start to goal.
inline std::vector<Eigen::Vector3d> vertices_of(const nlohmann::json& report) {
  const auto point = [](const nlohmann::json& p) {
    return Eigen::Vector3d(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
  };
  std::vector<Eigen::Vector3d> v{point(report["start"])};
  for (const auto& p : report["waypoints"]) v.push_back(point(p));
  v.push_back(point(report["goal"]));
  return v;
}

inline std::string cs2cs() { return COLUMBA_CS2CS; }
inline std::string ogrinfo() { return COLUMBA_OGRINFO; }

}  // namespace columba::mission::test
