#pragma once
// The rows that tie vehicles together (docs/spec.md §5.3–5.4), for one pair (i, j), i < j:
//
//   r = 0..M−1   separation at the common time t_m = τ_m·T_a, τ_m = (m + 1)/M, a the vehicle of
//                the pair that arrives first (T_i <= T_j: i): d − max(|p_i(t_m) − p_j(t_m)|, 1e-6)
//   r = M, M+1   (simultaneous arrival) T_i − T_j − s and T_j − T_i − s
//
// Vehicle a is at arc length τ_m·S_a; the other, b, at min(v_b·t_m, S_b). The pair shares the air
// from t = 0 (the starts, at least d apart by the scenario's check) until a lands at T_a, so
// t_1..t_M sample that interval evenly; a vehicle that has landed is no longer in the air.
// Each row is ≤ 0 exactly when its condition holds, and max(0, row) is its violation.
//
// Derivatives: through both points (trajectory.hpp), σ_a = τ·S_a, σ_b = v_b·t (or S_b once b has
// landed), t = τ·S_a/v_a, T = S/v. The choice of a is not smooth where T_i = T_j: there the
// derivative is the one of i (the one-sided choice, as uav_path takes them); and a distance below
// 1e-6 contributes 0, as a floored threat distance does.

#include <vector>

#include "fleet_model.hpp"
#include "trajectory.hpp"

namespace columba::fleet {

struct VehiclePair {
  int i = 0, j = 1;
  // The pair carries its M separation rows; false: a planner screened them out (the pair keeps
  // its arrival rows only), because the two never come near each other (fleet_form.hpp).
  bool sampled = true;
};

// The pair's first row: 0, or M when its separation rows are screened out.
inline int first_row(const FleetModel& model, VehiclePair pair) {
  return pair.sampled ? 0 : model.time_samples;
}

// Scratch for the derivatives of one row.
struct PairScratch {
  VertexAdjoint first, second;
};

// Row r of pair (i, j) (above). When grad_i (grad_j) is not null, adds weight·∂row/∂(block i)
// (block j) to it: 3·W + 1 entries, the speed last.
double pair_row(const FleetModel& model, const std::vector<Trajectory>& trajectories,
                VehiclePair pair, int r, double weight, double* grad_i, double* grad_j,
                PairScratch& scratch);

// The least distance of the pair over its M sampled common times (the rows' own distances).
double closest_approach(const FleetModel& model, const std::vector<Trajectory>& trajectories,
                        VehiclePair pair);

}  // namespace columba::fleet
