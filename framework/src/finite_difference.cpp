#include "columba/finite_difference.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "columba/error.hpp"
#include "columba/problem.hpp"

namespace columba {
namespace {

void check_arguments(const Problem& problem, ConstVectorRef x, VectorRef gradient, double c) {
  const auto dimension = problem.dimension();
  if (x.size() != dimension || gradient.size() != dimension)
    throw usage_error("finite_difference_gradient: the point has " + std::to_string(x.size()) +
                      " entries and the gradient " + std::to_string(gradient.size()) +
                      " but problem '" + problem.name() + "' has dimension " +
                      std::to_string(dimension));
  if (!(c > 0))
    throw usage_error("finite_difference_gradient: relative_step must be > 0, not " +
                      std::to_string(c));
}

// Column 0 is x; then one column per coordinate (forward) or two (central: high, then low).
Population difference_points(const Bounds& bounds, ConstVectorRef x, DifferenceScheme scheme,
                             double c) {
  const Eigen::Index n = x.size();
  const bool forward = scheme == DifferenceScheme::forward;
  Population points = x.replicate(1, 1 + (forward ? 1 : 2) * n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double h = c * std::max(1.0, std::abs(x[i]));
    if (forward) {
      points(i, 1 + i) =
          x[i] + h <= bounds.upper[i] ? x[i] + h : std::max(x[i] - h, bounds.lower[i]);
    } else {
      points(i, 1 + 2 * i) = std::min(x[i] + h, bounds.upper[i]);
      points(i, 2 + 2 * i) = std::max(x[i] - h, bounds.lower[i]);
    }
  }
  return points;
}

}  // namespace

double relative_step(const FiniteDifferenceOptions& options) {
  if (options.relative_step) return *options.relative_step;
  const double eps = std::numeric_limits<double>::epsilon();
  return options.scheme == DifferenceScheme::forward ? std::sqrt(eps) : std::cbrt(eps);
}

double finite_difference_gradient(Evaluator& evaluator, ConstVectorRef x, VectorRef gradient,
                                  const FiniteDifferenceOptions& options) {
  const double c = relative_step(options);
  check_arguments(evaluator.problem(), x, gradient, c);
  const bool forward = options.scheme == DifferenceScheme::forward;
  const Population points = difference_points(evaluator.problem().bounds(), x, options.scheme, c);
  const Vector costs = evaluator.evaluate_batch(points);
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const Eigen::Index high = forward ? 1 + i : 1 + 2 * i;
    const double low_cost = forward ? costs[0] : costs[2 + 2 * i];
    const double low_x = forward ? x[i] : points(i, 2 + 2 * i);
    const double spacing = points(i, high) - low_x;
    gradient[i] = spacing != 0.0 ? (costs[high] - low_cost) / spacing : 0.0;
  }
  return costs[0];
}

}  // namespace columba
