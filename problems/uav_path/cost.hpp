#pragma once
// The cost J of docs/spec.md §2.3 and its terms: the forward pass shared by evaluate(), the
// gradient, the least-squares form and the report.
//
//   J = c1·J_l + c2·J_t + c3·J_a + μ·violation
//   J_l = Σ_i l_i²                    (3-D segment lengths)
//   J_t = Σ_i (l_i/5)·Σ_k t_k·Σ_s 1/d_{s,k}⁴   (s: the five samples of segment i; d floored at
//   1e-6) J_a = Σ_i (z_{i−1} + z_i)/2 violation = Σ over the 6W + 7 check points of
//               max(0, z_g + clearance − z) + Σ_k max(0, r_k − d_k), plus, with whole-segment
//               checks, the same hinges at each segment's peaks (segment_peaks.hpp)

#include "model.hpp"
#include "workspace.hpp"

namespace columba::uav {

struct CostTerms {
  double length = 0;     // J_l
  double threat = 0;     // J_t
  double altitude = 0;   // J_a
  double violation = 0;  // before the penalty factor μ
  double total = 0;      // J
};

// Fills ws (vertices, segments, samples, ground heights, per-point threat sums, peaks) and returns
// the terms. With ground_gradient, ws.ground_dx/dy hold ∇z_g at every check point as well.
CostTerms forward(const Model& model, const double* decision, Workspace& ws, bool ground_gradient);

// The terrain hinge at check point j: max(0, z_g + clearance − z).
inline double terrain_hinge(const Model& m, const Workspace& ws, int j) {
  const double gap = ws.ground[j] + m.clearance - ws.z[j];
  return gap > 0 ? gap : 0.0;
}

// One evaluation: J at the decision vector (3W entries).
double cost(const Model& model, const double* decision);

}  // namespace columba::uav
