#pragma once
// report(x) of the fleet (docs/spec.md §5.5; docs/plugins.md, "Report keys" for several paths):
//   vehicles          per active vehicle: name, speed (km/s), arrival_time (s), then every key of
//                     uav_path's report of its path (start, goal, waypoints, ground, cost and its
//                     terms, violation, feasible, path_length, min_clearance, climb and turns)
//   cost              the form's cost at x
//   path_length       Σ of the vehicles' path lengths (km)
//   separation        d (km), the scenario's, which min_separation is held to
//   min_separation    min over the sampled common times of every pair of the 3-D distance (km);
//                     null with fewer than two vehicles in the air
//   arrival_spread    max − min of the arrival times (s)
//   separation_violation, arrival_violation   Σ max(0, row) over the pairs' rows of each kind
//   feasible          every vehicle feasible and both violations 0

#include <nlohmann/json.hpp>

#include "fleet_form.hpp"

namespace columba::fleet {

nlohmann::json fleet_report(const FleetForm& form, ConstVectorRef x);

}  // namespace columba::fleet
