#pragma once
// Finite-difference gradients evaluated through the run's evaluator, so that every difference is
// counted and budgeted like any other evaluation, and the 1 + D (forward) or 1 + 2D (central)
// points of one gradient go to the thread pool as one population.
//
// The difference points stay inside the bounds: a forward step that would leave the box steps
// backwards instead, and a central pair is cut at the bound (the quotient uses the actual spacing).
// Steps are relative, h = c * max(1, |x_i|), with c = sqrt(eps) (forward) or cbrt(eps) (central),
// the usual balance of truncation and rounding error.

#include "columba/evaluator.hpp"
#include "columba/problem.hpp"

namespace columba::nlopt {

enum class DifferenceScheme { forward, central };

// Returns f(x) and writes the approximate gradient. If the evaluation budget runs out part-way,
// the unevaluated points cost +inf and the gradient is meaningless; the caller stops the method
// (Evaluator::exhausted()) before it can use it.
double finite_difference_gradient(Evaluator& evaluator, const Bounds& bounds, ConstVectorRef x,
                                  DifferenceScheme scheme, VectorRef gradient);

}  // namespace columba::nlopt
