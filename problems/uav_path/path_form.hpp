#pragma once
// uav_path's path form (columba/path.hpp) in world coordinates (x east, y north, z up, km).
//
// The workspace is the axis-aligned box around the track's strip (u in [0, L], |v| <= half_width,
// z in [z_min, z_max]); valid() also asks for the strip itself, the terrain clearance and every
// threat, so a valid waypoint is one the decision vector can hold and the violation does not see.
// The cost decomposes exactly (docs/spec.md §2.3): a vertex carries μ times its own violation; a
// segment carries c1·l², its threat term, c3 times its mean altitude and μ times the violation at
// its five samples (and its peaks, with whole-segment checks). Summed over a path whose waypoints
// increase in u, that is J.

#include "columba/path.hpp"
#include "model.hpp"

namespace columba::uav {

class UavPathForm final : public PathForm {
 public:
  explicit UavPathForm(const Model& model);

  int waypoint_count() const override { return model_.waypoints; }
  Vector start() const override;
  Vector goal() const override;
  const Bounds& workspace() const override { return workspace_; }
  bool valid(ConstVectorRef p, double* clearance) const override;
  std::vector<Vector> decision_to_waypoints(ConstVectorRef x) const override;
  Vector waypoints_to_decision(const std::vector<Vector>& waypoints) const override;

  bool decomposes() const override { return true; }
  double vertex_cost(ConstVectorRef p) const override;
  double segment_cost(ConstVectorRef a, ConstVectorRef b) const override;

 private:
  const Model& model_;  // the problem's, which owns this form
  Bounds workspace_;
};

// Imported waypoints come in the order they are flown (a report's, a mission's), but their u
// comes back from x and y with rounding: waypoints that tie in u (a swarm's point on the bound
// u = L) could then be re-sorted (docs/spec.md §2.2's stable sort) into another path. A u within
// a millimetre behind the one before it, far beyond a mission's rounding, is set equal to it, so
// the sort keeps the given order. decision: the vector's first `waypoints` entries are the u.
void keep_visiting_order(VectorRef decision, int waypoints);

}  // namespace columba::uav
