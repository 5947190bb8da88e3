#pragma once
// The distance between the closest pair of a fleet's vehicles over time, from a fleet's report
// alone (its vehicles' paths and speeds), as docs/spec.md §5.2 flies them: every vehicle leaves its
// start at t = 0, flies its path P_0..P_{W+1} at its constant speed v along the 3-D arc length
// (at time t at arc length v·t, between the two vertices around it) and lands at T = S/v, after
// which it is no longer in the air. At a time t the closest pair is the least 3-D distance between
// two vehicles both in the air (t <= min(T_i, T_j)); the curve runs until the last two land.
//
// The fleet's own min_separation is this distance at the §5.3 samples; the figure draws it on a
// fine common grid, where it can dip between those samples.

#include <array>
#include <string>
#include <vector>

namespace columba::cli {

struct FleetVehicle {
  std::string name;
  double speed = 0;                         // km/s
  std::vector<std::array<double, 3>> path;  // P_0 .. P_{W+1}, km
};

// The vehicle's position at time t (s); its goal once landed.
std::array<double, 3> position_at(const FleetVehicle& vehicle, double t);
// T = S/v (s).
double arrival_time(const FleetVehicle& vehicle);

// The closest pair's distance (km) at time t, over the pairs both in the air; +inf when fewer
// than two are.
double closest_pair_distance(const std::vector<FleetVehicle>& vehicles, double t);

struct SeparationCurve {
  std::vector<double> time;      // s, from 0 to the last time two vehicles are in the air
  std::vector<double> distance;  // km
};
// closest_pair_distance on `intervals` + 1 equally spaced times from 0 to the second-latest
// arrival, the last time two vehicles share the air; empty with fewer than two vehicles.
SeparationCurve separation_over_time(const std::vector<FleetVehicle>& vehicles, int intervals);

}  // namespace columba::cli
