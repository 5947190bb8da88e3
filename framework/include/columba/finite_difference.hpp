#pragma once
// Finite-difference gradients of a problem's cost, for solvers that need a gradient the problem
// does not give (NLopt's LD_ methods with gradient = central or forward) and for checking one
// that it does give (check_gradient):
//
//   Vector g(problem.dimension());
//   const double f = columba::finite_difference_gradient(context.evaluator(), x, g);
//
// The scheme, per coordinate i, with e_i the i-th unit vector:
//   forward  g_i ≈ (f(x + h_i e_i) − f(x)) / h_i                 1 + D evaluations
//   central  g_i ≈ (f(x + h_i e_i) − f(x − h_i e_i)) / (2 h_i)   1 + 2D evaluations
// (central is the default: its error is O(h²) against forward's O(h), for twice the points).
//
// The step is relative, h_i = c · max(1, |x_i|), so that it scales with a large coordinate and
// stays c near zero. The default c balances truncation against rounding: sqrt(ε) ≈ 1.5e-8 for
// forward, cbrt(ε) ≈ 6.1e-6 for central (ε the double's epsilon); raise it for a noisy cost.
//
// Near a bound every difference point stays inside the box [lower, upper] (x itself inside it):
// a forward step that would pass the upper bound steps backwards instead, x − h_i (cut at the
// lower bound when the box is narrower than h_i); a central pair is cut at the bounds,
// min(x_i + h_i, upper_i) and max(x_i − h_i, lower_i), which makes it one-sided at a bound. The
// quotient divides by the spacing of the two points actually evaluated (the difference of their
// coordinates, not the nominal h_i or 2 h_i), so a cut pair is still a true difference quotient.
// A coordinate whose bounds coincide cannot move: its spacing is 0 and its component is 0.
//
// The 1 + D or 1 + 2D points go to the evaluator as one batch (Evaluator::evaluate_batch): they
// are counted and budgeted like any evaluation, evaluated in parallel on the run's thread pool,
// checked for NaN, and the best of them is remembered. The batch is x first, then per coordinate
// in order its forward point, or its high point and then its low point.

#include <optional>

#include "columba/evaluator.hpp"
#include "columba/types.hpp"

namespace columba {

enum class DifferenceScheme { forward, central };

struct FiniteDifferenceOptions {
  DifferenceScheme scheme = DifferenceScheme::central;
  // c in h_i = c · max(1, |x_i|); unset: sqrt(ε) for forward, cbrt(ε) for central. Must be > 0.
  std::optional<double> relative_step = std::nullopt;
};

// The step c for a scheme: options.relative_step, or the default above.
double relative_step(const FiniteDifferenceOptions& options);

// Returns f(x) and writes the approximate gradient into `gradient` (dimension() entries), with
// the bounds of evaluator.problem(). If the evaluation budget runs out part-way, the points left
// unevaluated cost +inf and the gradient is meaningless: the caller checks
// Evaluator::exhausted() before using it. Throws a usage error when x or gradient does not have
// dimension() entries or relative_step is not > 0.
double finite_difference_gradient(Evaluator& evaluator, ConstVectorRef x, VectorRef gradient,
                                  const FiniteDifferenceOptions& options = {});

}  // namespace columba
