#pragma once
// The sparsity of the Lagrangian's Hessian (optional), for refiners that use second derivatives
// on large constrained problems.
//
// Problems give no second derivatives. A refiner that wants them (the `ipopt` refiner's
// `hessian_approximation = differences`) forms the Hessian of the Lagrangian
// L = σ·f + Σ λ_i·g_i from differences of its gradient ∇f + Jᵀλ, which the sparse constrained
// form gives in one evaluation. Knowing where the Hessian can be nonzero, it perturbs together the
// columns that share no row, so a banded Hessian costs a handful of evaluations however large the
// problem: uav_path's, whose every term touches two neighbouring waypoints, costs nine at any
// number of waypoints. Against a quasi-Newton approximation that buys Newton's convergence: an
// iteration count that does not grow with the problem's size.
//
// A problem offers it by deriving from HessianStructure as well as from Problem (with a sparse
// constraint Jacobian: the differences read ∇g from it).

#include <vector>

#include "columba/export.hpp"
#include "columba/problem.hpp"

namespace columba {

class COLUMBA_EXPORT HessianStructure {
 public:
  virtual ~HessianStructure();

  // The entries of the lower triangle (row >= column) where ∇²f or any ∇²g_i may be nonzero
  // anywhere in the bounds, sorted by row then column, without duplicates, inside
  // dimension() x dimension() (check_hessian_structure() tests all that). An entry may be zero at
  // some x; a nonzero outside them is a bug in the problem (the differences would add it to
  // another entry's value). An empty list says that this instance knows none (a refiner then
  // treats its Hessian as dense).
  virtual std::vector<JacobianEntry> lagrangian_hessian_structure() const = 0;
};

// The problem's Hessian structure, or null when it offers none.
COLUMBA_EXPORT const HessianStructure* hessian_structure(const Problem& problem);

// Throws an Error naming the problem and the first offending entry unless structure is sorted by
// row then column, has no duplicates, lies in the lower triangle and inside
// dimension() x dimension().
COLUMBA_EXPORT void check_hessian_structure(const Problem& problem,
                                            const std::vector<JacobianEntry>& structure);

}  // namespace columba
