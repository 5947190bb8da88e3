#include "spso_path_form.hpp"

#include <algorithm>
#include <limits>

#include "columba/error.hpp"
#include "spso_cost.hpp"

namespace columba::spso {

SpsoPathForm::SpsoPathForm(const Scenario& scenario, const Terrain& terrain, Encoding encoding,
                           int nodes)
    : scenario_(scenario),
      terrain_(terrain),
      encoding_(encoding),
      nodes_(nodes),
      workspace_(
          encoding_bounds(Encoding::cartesian, scenario, 1, terrain.columns(), terrain.rows())) {}

Vector SpsoPathForm::start() const {
  return Eigen::Vector3d(scenario_.start_x, scenario_.start_y, scenario_.start_z);
}

Vector SpsoPathForm::goal() const {
  return Eigen::Vector3d(scenario_.goal_x, scenario_.goal_y, scenario_.goal_z);
}

bool SpsoPathForm::valid(ConstVectorRef p, double* clearance) const {
  double margin = std::numeric_limits<double>::infinity();
  for (const Threat& threat : scenario_.threats) {
    const double d = point_segment_distance(threat.x, threat.y, p[0], p[1], p[0], p[1]);
    margin = std::min(margin, d - (threat.radius + kDroneSize));
  }
  if (clearance != nullptr) *clearance = margin;
  return workspace_.contains(p) && margin >= 0;
}

std::vector<Vector> SpsoPathForm::decision_to_waypoints(ConstVectorRef x) const {
  Vector nodes = x;
  if (encoding_ == Encoding::spherical)
    spherical_to_cartesian(scenario_, terrain_.columns(), terrain_.rows(), x, nodes);
  std::vector<Vector> waypoints;
  for (int k = 0; k < nodes_; ++k)
    waypoints.push_back(Eigen::Vector3d(nodes[k], nodes[nodes_ + k], nodes[2 * nodes_ + k]));
  return waypoints;
}

Vector SpsoPathForm::waypoints_to_decision(const std::vector<Vector>& waypoints) const {
  if (waypoints.size() != static_cast<std::size_t>(nodes_))
    throw Error("spso_uav's path form takes " + std::to_string(nodes_) + " waypoints, not " +
                std::to_string(waypoints.size()));
  Vector nodes(3 * nodes_);
  for (int k = 0; k < nodes_; ++k) {
    const Vector& p = waypoints[static_cast<std::size_t>(k)];
    nodes[k] = p[0];
    nodes[nodes_ + k] = p[1];
    nodes[2 * nodes_ + k] = p[2];
  }
  if (encoding_ == Encoding::cartesian) return nodes;
  Vector spherical(3 * nodes_);
  cartesian_to_spherical(scenario_, nodes, spherical);
  return spherical;
}

}  // namespace columba::spso
