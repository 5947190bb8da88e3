#pragma once
// The benchmark's cost (MyCost.m), term by term, with its arithmetic reproduced operation for
// operation where the order changes the last bits (see README.md, "Quirks").

#include "spso_path.hpp"

namespace columba::spso {

struct CostTerms {
  double length = 0.0;      // J1: 3-D length over absolute altitudes
  double threat = 0.0;      // J2: threat proximity, +inf through a threat
  double altitude = 0.0;    // J3: sum of |z - (z_min + z_max) / 2| over the nodes
  double smoothness = 0.0;  // J4: turning and climb-change angles above 45 degrees

  // MyCost.m's weights b1..b4 = 5, 1, 10, 1, summed in its order.
  double total() const { return 5.0 * length + 1.0 * threat + 10.0 * altitude + 1.0 * smoothness; }
};

// DistP2S.m: the distance from point (px, py) to the segment a-b in the plane.
double point_segment_distance(double px, double py, double ax, double ay, double bx, double by);

double length_cost(const PathView& path);
double threat_cost(const PathView& path);
double altitude_cost(const PathView& path);
double smoothness_cost(const PathView& path);

// All four terms; requires every point of the path to be indexable.
CostTerms cost_terms(const PathView& path);

// The same terms with MyCost.m's two +inf cases continued by their finite formulas: J2 charges
// (R + 11) − d also inside R + 1, and J3 charges |z − 150| also below ground. The objective f of
// the constrained form; equal to cost_terms() bit for bit wherever that is finite.
CostTerms objective_terms(const PathView& path);

}  // namespace columba::spso
