#pragma once
// report(x) of the UAV problem: the path in world coordinates, J and its terms, and the metrics
// of docs/spec.md §2.4. Keys:
//   start, goal             [x, y, z] of P_0 and P_{W+1}
//   waypoints               the W interior vertices P_1..P_W in visiting order, each [x, y, z]
//   ground                  the terrain height z_g under each vertex P_0..P_{W+1} (km), exactly
//                           as the cost sees it
//   cost                    J = c1·length_cost + c2·threat_cost + c3·altitude_cost + μ·violation
//   length_cost, threat_cost, altitude_cost   J_l, J_t, J_a (unweighted)
//   violation, feasible     the penalty sum before μ, and violation == 0
//   path_length             Σ l_i (km)
//   min_clearance           min over the check points of z − z_g
//   max_climb_deg           max over segments of atan2(|Δz|, horizontal length), degrees
//   max_turn_deg            max over P_1..P_W of the angle between the horizontal directions of
//                           the segments before and after; vertices next to a segment of zero
//                           horizontal length are skipped (0 when all are)
//   mean_turn_deg           the mean of those turn angles over the vertices not skipped (0 when
//                           all are): the smoothness of the whole path, where max_turn_deg is
//                           its sharpest corner

#include <nlohmann/json.hpp>

#include "model.hpp"

namespace columba::uav {

nlohmann::json report(const Model& model, const double* decision);

}  // namespace columba::uav
