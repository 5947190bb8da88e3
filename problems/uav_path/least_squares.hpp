#pragma once
// The least-squares form of J for Gauss-Newton methods (Ceres' Levenberg-Marquardt): residuals
// r(x) with Σ r² = J wherever the path is feasible. Rows, in this order (n = W + 1 segments,
// K threats, C = 6W + 7 check points laid out as in model.hpp):
//
//   3n     √c1·(P_i − P_{i−1}), components x, y, z of segment i          Σ = c1·J_l
//   n      √(c3·h̄_i), h̄_i = (z_{i−1} + z_i)/2                           Σ = c3·J_a
//   5nK    √(c2·(l_i/5)·t_k) / d², segment-major, then sample, then threat  Σ = c2·J_t
//   C      √μ·max(0, z_g + clearance − z) per check point
//   C·K    √μ·max(0, r_k − d), check-point-major, then threat
//   n(1+K) √μ·max(0, gap) per peak, with whole-segment checks (segment_peaks.hpp; else none)
//
// The one difference from J: the penalties enter squared (μ·hinge² instead of μ·hinge), so the
// sum of squares equals J only where the violation is 0. A mean altitude h̄ < 0 (possible only
// with z_min < 0) enters as 0. Where a square root's argument is 0 (h̄ = 0, l_i = 0) its
// Jacobian entry is taken as 0.

#include <Eigen/Core>

#include "model.hpp"

namespace columba::uav {

Eigen::Index residual_count(const Model& model);

// Writes r(x) into residuals (residual_count() entries) and, when jacobian is not null, the
// residual_count() × 3W row-major Jacobian.
void residuals(const Model& model, const double* decision, double* residuals, double* jacobian);

}  // namespace columba::uav
