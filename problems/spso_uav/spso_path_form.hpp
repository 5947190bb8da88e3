#pragma once
// spso_uav's path form (columba/path.hpp), in the benchmark's own coordinates: x along the
// terrain's columns, y along its rows, z the height above ground, as the Cartesian decision
// vector holds a node.
//
// - The workspace is the Cartesian box x in [1, columns], y in [1, rows], z in [z_min, z_max]:
//   every point of it is on the grid and above ground.
// - valid() asks for the box and for every threat's collision cylinder to be clear, d >= R + 1
//   with d the xy-distance as DistP2S.m measures it; the clearance is min over the threats of
//   d − (R + 1). Both are the constraint rows (spso_constraints.hpp) of a zero-length segment at
//   the point, so validity agrees with the constrained form's violation bit for bit. The terrain
//   is no obstacle: z is a height above it.
// - Waypoints are the nodes themselves in the Cartesian encoding; in the spherical one they are
//   SphericalToCart.m's nodes, and back through cartesian_to_spherical(). A step longer than the
//   encoding's r_max, climbing more than 45 degrees or heading more than 45 degrees off its centre
//   has no spherical vector in the bounds: the vector returned is exact but outside them, and the
//   planners' clamp into the bounds moves the path from that step on.
// - No decomposition: J4 charges the turn and the change of climb angle at each interior point, a
//   term of two consecutive segments, so J is no sum of vertex and segment terms. The lattice,
//   which scores partial paths by the decomposition, refuses the problem; OMPL's planners
//   (objective=auto) minimise the path length in this box, and the problem scores their path.

#include "columba/path.hpp"
#include "spso_encoding.hpp"

namespace columba::spso {

class SpsoPathForm final : public PathForm {
 public:
  // The problem's scenario and terrain, which outlive this form; n nodes in this encoding.
  SpsoPathForm(const Scenario& scenario, const Terrain& terrain, Encoding encoding, int nodes);

  int waypoint_count() const override { return nodes_; }
  Vector start() const override;
  Vector goal() const override;
  const Bounds& workspace() const override { return workspace_; }
  bool valid(ConstVectorRef p, double* clearance) const override;
  std::vector<Vector> decision_to_waypoints(ConstVectorRef x) const override;
  Vector waypoints_to_decision(const std::vector<Vector>& waypoints) const override;

 private:
  const Scenario& scenario_;
  const Terrain& terrain_;
  Encoding encoding_;
  int nodes_;
  Bounds workspace_;
};

}  // namespace columba::spso
