#pragma once
// A finite-difference check of a problem's gradient, for plugin authors' tests:
//
//   const auto check = columba::check_gradient(problem, x);
//   EXPECT_TRUE(check.passed) << check.message;
//
// Compares evaluate_with_gradient(x) with the central differences of evaluate() that
// columba/finite_difference.hpp computes,
//   g_i ≈ (f(x + h_i e_i) − f(x − h_i e_i)) / (2 h_i),  h_i = step · max(1, |x_i|),
// component by component, and checks that evaluate_with_gradient returns evaluate's cost. The
// error is relative to the gradient's scale, max(1, largest |numeric component|), so that a
// component near zero is not held to a relative tolerance it cannot meet. Choose x away from kinks
// of the cost (a hinge at 0, an |·|): central differences are wrong there, not the gradient; and
// at least h_i inside the bounds, where the differences are cut to one side (an O(h) error).

#include <string>

#include "columba/problem.hpp"
#include "columba/types.hpp"

namespace columba {

struct GradientCheckOptions {
  // Relative step h_i / max(1, |x_i|). 1e-6 balances truncation (∝ h²) and rounding (∝ ε/h) for
  // a smooth cost of moderate size; raise it for a noisy cost.
  double step = 1e-6;
  // The largest error accepted, relative to the gradient's scale (see above).
  double tolerance = 1e-6;
};

struct GradientCheck {
  Vector analytic;             // the problem's gradient at x
  Vector numeric;              // central differences
  double cost = 0.0;           // evaluate(x)
  double gradient_cost = 0.0;  // what evaluate_with_gradient(x) returned with the gradient
  double max_error = 0.0;      // max_i |analytic_i − numeric_i| / scale
  Eigen::Index worst = -1;     // the component with that error (-1 when the dimension is 0)
  bool passed = false;         // max_error <= tolerance and gradient_cost == cost (to rounding)
  std::string message;         // what failed, naming the component and both values; empty if none
};

// Throws a usage error when the problem has no gradient (has_gradient() is false) or x does not
// have dimension() entries. 2·D + 2 calls: evaluate_with_gradient directly (so that a NaN
// component is reported, not thrown), the differences as one batch through an evaluator with no
// budget and no thread pool (so a NaN or infinite cost throws naming the point, as in a run).
GradientCheck check_gradient(const Problem& problem, ConstVectorRef x,
                             const GradientCheckOptions& options = {});

}  // namespace columba
