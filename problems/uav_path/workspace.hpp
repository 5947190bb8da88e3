#pragma once
// Scratch arrays of one evaluation, one set per thread. They grow to the largest model a thread
// has seen and are then reused, so evaluate() allocates only on a thread's first call (or first
// call with a larger W or more threats).

#include <vector>

#include "model.hpp"

namespace columba::uav {

struct Workspace {
  std::vector<int> order;          // W: the decision index of vertex P_j is order[j − 1]
  std::vector<int> order_scratch;  // W: the merge sort's second buffer
  std::vector<double> x, y, z;     // check points, laid out as described in model.hpp
  std::vector<double> ground;      // z_g at each check point
  std::vector<double> ground_dx, ground_dy;             // its gradient (gradient passes only)
  std::vector<double> seg_dx, seg_dy, seg_dz, seg_len;  // segment i at index i − 1
  std::vector<double> sample_len;  // per sample: the length of its segment (gradient passes only)
  std::vector<double> threat_density;  // per sample: Σ_k t_k / d⁴ (index: check index − W − 2)
  std::vector<double> threat_hinge;    // per check point: Σ_k max(0, r_k − d)
  std::vector<double> adj_x, adj_y, adj_z;  // reverse-mode adjoints ∂J/∂(check point)
  // Per peak of a whole-segment check (segment_peaks.hpp): its fraction of the segment, its gap
  // and the gap's gradient with respect to the peak point.
  std::vector<double> peak_t, peak_gap, peak_gx, peak_gy, peak_gz;
  // The constrained form's terrain pieces at every check point, piece p at p·n_c + j.
  std::vector<double> piece_z, piece_dx, piece_dy;

  void fit(const Model& model);
};

// The calling thread's workspace, fitted to the model.
Workspace& thread_workspace(const Model& model);

}  // namespace columba::uav
