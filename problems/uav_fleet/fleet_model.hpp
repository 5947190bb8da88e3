#pragma once
// The compiled fleet: one uav_path model per vehicle (the world with the vehicle's start, goal and
// W, so each vehicle's cost is uav_path's to the bit) and the layout of the decision vector.
//
// Decision vector (docs/spec.md §5.1): vehicle-major blocks, block k = (u, v, h of vehicle k's
// W_k waypoints as uav_path lays them out, then its speed v_k in km/s): 3·W_k + 1 entries.

#include <optional>
#include <vector>

#include "fleet_scenario.hpp"
#include "model.hpp"

namespace columba::fleet {

struct FleetModel {
  FleetScenario scenario;
  std::vector<uav::Model> vehicles;
  std::vector<int> offsets;  // first column of each vehicle's block
  int dimension = 0;
  int time_samples = 1;  // M: separation samples per pair of vehicles
  double separation = 0, tolerance = 0, penalty = 0;
  bool simultaneous = false;

  int vehicle_count() const { return static_cast<int>(vehicles.size()); }
  int block_size(int k) const { return vehicles[static_cast<std::size_t>(k)].dimension() + 1; }
  // Column of vehicle k's speed, within its block.
  int speed_index(int k) const { return vehicles[static_cast<std::size_t>(k)].dimension(); }
  // Rows of the interaction between two vehicles: M separation samples, then (simultaneous
  // arrival) two arrival rows.
  int pair_rows() const { return time_samples + (simultaneous ? 2 : 0); }
};

// The default M for a scenario: enough samples that a vehicle flying its straight line moves at
// most d/2 between two of them, ceil(2·max_k |goal_k − start_k| / d), within [16, 512].
int default_time_samples(const FleetScenario& scenario);

// Builds every vehicle's model (usage errors name "vehicles[k].start" and so on); waypoints, when
// given, replaces every vehicle's W; time_samples replaces the default M.
FleetModel build_fleet_model(FleetScenario scenario, std::optional<int> waypoints,
                             std::optional<int> time_samples);

}  // namespace columba::fleet
