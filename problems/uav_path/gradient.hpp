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

#include "cost.hpp"
#include "model.hpp"
#include "workspace.hpp"

namespace columba::uav {

// The terms at x, with the gradient of c1·J_l + c2·J_t + c3·J_a + mu·violation in gradient
// (mu = model.penalty: the gradient of J; mu = 0: of the constrained form's objective). ws is
// left as the forward pass filled it.
CostTerms terms_and_gradient(const Model& model, const double* decision, double mu,
                             double* gradient, Workspace& ws);

// Returns J and writes dJ/dx (3W entries) into gradient.
double cost_and_gradient(const Model& model, const double* decision, double* gradient);

}  // namespace columba::uav
