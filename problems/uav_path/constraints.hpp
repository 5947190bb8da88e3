#pragma once
// The constrained form of the UAV problem (docs/spec.md §2.3): the same check points as the
// violation, so that on a vector whose waypoints are sorted along the track, g <= 0 everywhere
// exactly when the violation is 0.
//
//   f = c1·J_l + c2·J_t + c3·J_a          (J without the penalty)
//   g, in this order, with n_c = 6W + 7 check points, P terrain pieces and K threats:
//     p·n_c + j              piece_p(x_j, y_j) + clearance − z_j     terrain, P·n_c rows
//     P·n_c + k·n_c + j      r_k − max(d_jk, 1e-6)                    threat k, K·n_c rows
//     (P + K)·n_c + p        gap of peak p (segment_peaks.hpp)        whole-segment checks only,
//                                                                     (1 + K)(W + 1) rows
//     then i = 0..W−2        u_{i+1} − u_{i+2}                        waypoint order (optional)
//
// Why these forms. The analytic terrain is A·|S|; its crease at S = 0 is the valley floor where
// the cheapest paths fly, and a kinked constraint stalls SLSQP there, so the terrain is posed as
// its two smooth pieces A·S and −A·S (Terrain::pieces()). r − d is the violation's own hinge
// argument, smooth away from the axis. The cost sorts waypoints by u, which is not smooth where
// two swap; the order rows (linear) keep a local solve on one ordering, and canonical_point()
// sorts a start so that they hold there. A terrain peak's row is on the terrain itself, not its
// pieces: its point is where the terrain, not a piece, rises highest above the segment. The rows at
// P_0 and P_{W+1} are constants (start and goal are feasible by construction) and are kept so that
// the layout is the violation's.
//
// The sparse Jacobian is banded: a terrain row depends on (u, v, h) and a threat row on (u, v) of
// the one or two waypoints its check point blends (a vertex, or the two ends of a segment), an
// order row on u_i and u_{i+1}. Vertex P_j is waypoint j − 1 only on a vector sorted along the
// track; the band is the exact Jacobian there, which is every point where the order rows hold.
// Elsewhere the values are those at sorted_along_track(x) (the same path, the same g): the
// waypoints' derivatives relabelled by their place along the track.
//
// Every derivative is exact (reverse mode through samples and the frame, as gradient.hpp) and
// tested against central differences.

#include <vector>

#include "columba/problem.hpp"
#include "model.hpp"

namespace columba::uav {

int constraint_count(const Model& model, bool order_rows);

// Writes g (constraint_count rows) and returns {f, J}. When objective_gradient is not null, also
// ∇f (3W entries) and the row-major constraint_count x 3W Jacobian into jacobian.
ConstrainedValue evaluate_constrained(const Model& model, const double* decision, bool order_rows,
                                      double* constraints, double* objective_gradient,
                                      double* jacobian);

// The band's entries, sorted by row then column (columba::JacobianEntry's contract).
std::vector<JacobianEntry> jacobian_structure(const Model& model, bool order_rows);

// The lower triangle of the Lagrangian's Hessian (columba/hessian_structure.hpp), sorted by row
// then column: waypoints that share a segment, all three coordinates. Exact, like the band, on
// vectors sorted along the track.
std::vector<JacobianEntry> lagrangian_hessian_structure(const Model& model);

// Writes g and ∇f as evaluate_constrained does, and the Jacobian's values at the entries of
// jacobian_structure() (at sorted_along_track(decision); see above) into values.
ConstrainedValue evaluate_constrained_sparse(const Model& model, const double* decision,
                                             bool order_rows, double* constraints,
                                             double* objective_gradient, double* values);

// The decision vector with its waypoints sorted by u (stable): the same path, the same cost.
Vector sorted_along_track(const Model& model, ConstVectorRef decision);

}  // namespace columba::uav
