#pragma once
// Whole-segment checks (docs/spec.md §2.3, the scenario's whole_segments). Five samples a segment
// can miss a ridge narrower than their spacing, or the edge of a cylinder that a long segment
// clips between two of them. With the checks on, every segment is also checked at its peaks:
// where the terrain rises highest above it (Terrain::highest_point) and where it passes
// nearest each threat's axis. Each peak carries its own gap only, z_g + clearance − z at the
// terrain's and r_k − max(d_k, 1e-6) at threat k's, each the largest of its kind anywhere on the
// segment: max(0, gap) is 0 at every peak exactly when the whole segment is clear.
//
// Peak k of segment i (k = 0 the terrain's, k = 1 + j threat j's) is at index
// (1 + K)·(i − 1) + k of the workspace's peak arrays, at fraction peak_t of the segment.
//
// Derivatives: a peak's fraction t maximises its gap along the segment, so the gap's derivative
// in t vanishes there (or t is an end of the segment, which does not move with the path), and
// the gap's gradient is the one at t held fixed: (1 − t)·∇ to the segment's start, t·∇ to its
// end, ∇ = (∂z_g/∂x, ∂z_g/∂y, −1) for the terrain and −(p − c_k)/d_k in xy for a threat. A
// terrain peak on a crease (a raster's line of cell centres) stays on it instead, which changes
// ∇'s component across the crease (segment_peaks.cpp).

#include "model.hpp"
#include "workspace.hpp"

namespace columba::uav {

// Peaks of every segment of the path in ws (vertices and segments placed): ws.peak_t, peak_gap
// and the gradient of each gap with respect to its peak point, peak_gx/gy/gz. Nothing when the
// model has no whole-segment checks.
void place_peaks(const Model& model, Workspace& ws);

// Σ max(0, gap) over every peak.
double peak_violation(const Model& model, const Workspace& ws);

// Adds μ·∇ max(0, gap) of every peak to the adjoints of its segment's two vertices.
void add_peak_adjoints(const Model& model, double mu, Workspace& ws);

// Σ max(0, gap) over the peaks of one segment from a to b (x, y, z each): the path form's share.
double segment_peak_violation(const Model& model, const double* a, const double* b);

}  // namespace columba::uav
