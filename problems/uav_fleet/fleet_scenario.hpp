#pragma once
// A fleet's scenario (docs/spec.md §5): the world of a uav_path scenario (terrain, threats,
// weights, bounds, clearance, penalty, geo) with several vehicles over it, each from its own
// start to its own goal, a speed range, the separation d between any two vehicles at the same
// time, and how they must arrive. The format is documented in problems/uav_fleet/README.md.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "scenario.hpp"

namespace columba::fleet {

// Ground speed along the path, km/s: constant in [min, max] over the whole flight.
struct SpeedRange {
  double min = 0.05, max = 0.1;
};

struct VehicleSpec {
  std::string name;
  uav::Point3 start, goal;
  int waypoints = 1;
  SpeedRange speed;
};

enum class ArrivalMode {
  free,          // every vehicle arrives when its path and speed bring it there
  simultaneous,  // every two arrival times lie within `tolerance` seconds of each other
};

struct FleetScenario {
  // The world: every key of a uav_path scenario but start, goal and waypoints (those of the first
  // vehicle are copied in, so the struct is a complete scenario of one vehicle).
  uav::Scenario world;
  std::vector<VehicleSpec> vehicles;
  double separation = 0;  // d, km: the least 3-D distance between two vehicles in the air
  ArrivalMode arrival = ArrivalMode::free;
  double tolerance = 0;  // s, simultaneous arrival only
};

// Parses and validates; every error is a usage error naming `source` and the key
// ("vehicles[1].speed.min").
FleetScenario parse_fleet_scenario(std::string_view text, const std::string& source,
                                   const std::filesystem::path& base_dir = {});
FleetScenario load_fleet_scenario_file(const std::filesystem::path& file);

}  // namespace columba::fleet
