#pragma once
// The exact gradient of J by reverse-mode differentiation of the forward pass (cost.hpp): the
// adjoint of every check point is accumulated first, then pushed through the samples (a sample
// at fraction s of P_{i−1}P_i gives (1 − s) of its adjoint to P_{i−1} and s to P_i), the segment
// lengths, and finally the frame transform. Costs about one more threat pass than evaluate().
//
// J is differentiable almost everywhere; where it is not, we take these one-sided choices:
// a hinge exactly at 0 contributes 0; |·| of the terrain at 0 contributes 0; a floored distance
// (d < 1e-6) contributes 0; a zero-length segment contributes 0 through its length; at a tie in u
// the order of the stable sort is kept (the gradient is that of the path the vector encodes).

#include "model.hpp"

namespace columba::uav {

// Returns J and writes dJ/dx (3W entries) into gradient.
double cost_and_gradient(const Model& model, const double* decision, double* gradient);

}  // namespace columba::uav
