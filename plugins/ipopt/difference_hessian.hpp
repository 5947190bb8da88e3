#pragma once
// The Hessian of a Lagrangian L = σ·f + Σ λ_i·g_i by forward differences of its gradient, over a
// known sparsity (Curtis, Powell & Reid 1974, in the symmetric use of Powell & Toint 1979), so
// that IPOPT takes Newton steps on problems that give first derivatives only.
//
// Columns that share no row of the Hessian are perturbed together: a greedy distance-2 colouring
// of the sparsity puts them in groups, and each group costs one gradient, at
// x + Σ_{j in group} h_j·e_j. Entry (i, j) is read off the group of j, in which column j alone
// touches row i: H_ij ≈ (∇L(x + δ)_i − ∇L(x)_i) / h_j. Both triangles are estimated so and
// averaged, which makes the result symmetric. A banded Hessian needs as many groups as its
// band is wide, whatever its size: nine for uav_path's 3×3 blocks on three block diagonals,
// at any number of waypoints. Without a structure every column is its own group (n gradients)
// and the whole lower triangle is estimated.
//
// Steps are h_j = sqrt(ε)·max(1, |x_j|), the forward-difference step of finite_difference.hpp,
// taken backwards where x_j + h_j would leave the box, so that every point lies inside it.

#include <functional>
#include <vector>

#include "columba/problem.hpp"

namespace columba::ipopt {

class DifferenceHessian {
 public:
  // lower: the lower triangle's entries (check_hessian_structure()'s contract); empty, the dense
  // lower triangle of an n x n Hessian.
  DifferenceHessian(std::vector<JacobianEntry> lower, Eigen::Index n);

  // The entries whose values evaluate() writes, in this order.
  const std::vector<JacobianEntry>& entries() const { return entries_; }
  // Gradients per Hessian, beside the one at x.
  int group_count() const { return static_cast<int>(members_.size()); }

  // ∇L at a point; false abandons the Hessian (a spent budget, a failed evaluation).
  using Gradient = std::function<bool(const Vector& point, Vector& gradient)>;

  // Writes the values at entries() from ∇L(x) (given) and one gradient per group; false when a
  // gradient call returned false.
  bool evaluate(const Vector& x, const Vector& gradient_at_x, const Bounds& bounds,
                const Gradient& gradient, double* values) const;

 private:
  std::vector<JacobianEntry> entries_;
  std::vector<int> group_of_;                       // per column
  std::vector<std::vector<Eigen::Index>> members_;  // per group, its columns
};

}  // namespace columba::ipopt
