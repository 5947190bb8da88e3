#pragma once
// A planner's path as the problem's waypoints: OMPL's path has as many vertices as its tree gave
// it, the decision vector exactly W. The path is the polyline through its vertices (the first is
// the start, the last the goal); the W waypoints sit at arc lengths j·L/(W + 1), j = 1..W, so
// start and goal stay where they are (excluded, as the path form wants) and the waypoints are
// evenly spaced along the path the planner found.

#include <vector>

#include "columba/types.hpp"

namespace columba::ompl {

// polyline: at least two vertices. A path of length 0 puts every waypoint at its start.
std::vector<Vector> resample(const std::vector<Vector>& polyline, int waypoints);

}  // namespace columba::ompl
