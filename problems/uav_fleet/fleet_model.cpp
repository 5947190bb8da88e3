#include "fleet_model.hpp"

#include <algorithm>
#include <cmath>

#include "json_reader.hpp"

namespace columba::fleet {

namespace {

constexpr int kMinTimeSamples = 16, kMaxTimeSamples = 512;

uav::Scenario vehicle_scenario(const FleetScenario& fleet, const VehicleSpec& vehicle) {
  uav::Scenario s = fleet.world;
  s.name = fleet.world.name + "/" + vehicle.name;
  s.start = vehicle.start;
  s.goal = vehicle.goal;
  s.waypoints = vehicle.waypoints;
  s.best_known_cost.reset();
  return s;
}

}  // namespace

int default_time_samples(const FleetScenario& s) {
  if (!(s.separation > 0)) return kMinTimeSamples;
  double longest = 0;
  for (const VehicleSpec& v : s.vehicles)
    longest = std::max(longest, std::sqrt((v.goal.x - v.start.x) * (v.goal.x - v.start.x) +
                                          (v.goal.y - v.start.y) * (v.goal.y - v.start.y) +
                                          (v.goal.z - v.start.z) * (v.goal.z - v.start.z)));
  const double samples = std::ceil(2 * longest / s.separation);
  return static_cast<int>(std::clamp(samples, double{kMinTimeSamples}, double{kMaxTimeSamples}));
}

FleetModel build_fleet_model(FleetScenario scenario, std::optional<int> waypoints,
                             std::optional<int> time_samples) {
  FleetModel m;
  m.time_samples = time_samples.value_or(default_time_samples(scenario));
  m.scenario = std::move(scenario);
  const FleetScenario& s = m.scenario;
  for (std::size_t k = 0; k < s.vehicles.size(); ++k) {
    m.vehicles.push_back(uav::build_model(vehicle_scenario(s, s.vehicles[k]), waypoints,
                                          uav::JsonReader::element("vehicles", k)));
    m.offsets.push_back(m.dimension);
    m.dimension += m.block_size(static_cast<int>(k));
  }
  m.separation = s.separation;
  m.tolerance = s.tolerance;
  m.penalty = s.world.penalty;
  m.simultaneous = s.arrival == ArrivalMode::simultaneous;
  return m;
}

}  // namespace columba::fleet
