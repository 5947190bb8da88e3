#pragma once
// From a mission file back to a problem's decision vector, so `columba evaluate --mission`
// scores someone else's mission on our cost.
//
//   1. the file's vertices (take-off first) go to the local frame through the report's "geo";
//      heights above home use the file's home altitude, heights above terrain the problem's
//      own terrain (its report's "ground" under each point);
//   2. the first and last vertex must be the problem's start and goal, within a tolerance;
//   3. the vertices between are the waypoints. When their count is not the problem's W the
//      import is refused, unless resampling is asked for: then W points are laid at equal
//      3-D arc length along the mission's polyline (which cuts its corners: the path changes);
//   4. the path form's waypoints_to_decision() gives the decision vector.

#include <Eigen/Core>
#include <filesystem>
#include <functional>
#include <vector>

#include "columba/mission/formats.hpp"
#include "columba/problem.hpp"

namespace columba::mission {

struct ImportSettings {
  bool resample = false;
  // How far (metres, 3-D) the mission's first and last vertex may lie from start and goal.
  double endpoint_tolerance_m = 1.0;

  // A usage error naming --endpoint-tolerance unless it is in [0, kMaxEndpointToleranceM].
  void validate() const;
};
// The largest --endpoint-tolerance: a quarter of the Earth's circumference, in metres.
inline constexpr double kMaxEndpointToleranceM = 1e7;

// The terrain height (local km) under each of the given local points.
using GroundFunction = std::function<std::vector<double>(const std::vector<Eigen::Vector3d>&)>;

// The file's vertices in local km. `ground` is called only for heights above terrain.
std::vector<Eigen::Vector3d> local_vertices(const ImportedPath& path, const LocalFrame& frame,
                                            const GroundFunction& ground, const std::string& file);

// W points at equal 3-D arc length strictly between the polyline's ends.
std::vector<Eigen::Vector3d> resample_interior(const std::vector<Eigen::Vector3d>& polyline,
                                               int count);

// The whole import (steps 1–4). A usage error naming the file or the problem on any refusal.
Vector import_mission(const Problem& problem, const std::filesystem::path& file, Format format,
                      const ImportSettings& settings);

// A fleet's mission (columba/mission/fleet.hpp) back to the fleet's decision vector: every
// vehicle's path, from its own file FILE-NAME.EXT (.plan, .waypoints) or from the one file FILE
// (KML, GeoJSON, GPX: the paths matched to the vehicles by name), through steps 1–3 against that
// vehicle's start, goal and W, with the speed the file sets; then the problem's import_point
// with {"vehicles": [{"name", "waypoints", "speed"}, ...]}. For problems whose report has
// "vehicles" (docs/plugins.md, several paths). A usage error naming the file, the path and the
// vehicle on any refusal: a missing file, a count or a name that is not the scenario's, a path
// of another vehicle, no speed.
Vector import_fleet_mission(const Problem& problem, const std::filesystem::path& file,
                            Format format, const ImportSettings& settings);

}  // namespace columba::mission
