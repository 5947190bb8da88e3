#pragma once
// The problems the `columba evaluate` fuzz targets score what they read on: uav_path on the
// bundled map1 with W waypoints, one per W, built on first use.

#include <map>
#include <memory>

#include "bundled_maps.hpp"
#include "uav_problem.hpp"

namespace columba::fuzz {

// Scoring is linear in W: beyond this the targets would spend their time there.
inline constexpr int kMaxEvaluatedWaypoints = 32;

inline const uav::UavPathProblem& map1_problem(int waypoints) {
  static std::map<int, std::unique_ptr<uav::UavPathProblem>> problems;
  auto& problem = problems[waypoints];
  if (!problem)
    problem = std::make_unique<uav::UavPathProblem>(
        uav::build_model(uav::parse_scenario(uav::bundled_map("map1"), "map1"), waypoints));
  return *problem;
}

// What `columba evaluate` does with the point: the cost and the report, printed.
inline void evaluate_like_the_cli(const uav::UavPathProblem& problem, const Vector& x) {
  static_cast<void>(problem.evaluate(x));
  nlohmann::json report = problem.report(x);
  report["in_bounds"] = problem.bounds().contains(x);
  static_cast<void>(report.dump(2));
}

}  // namespace columba::fuzz
