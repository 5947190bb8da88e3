#include "finite_difference.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace columba::nlopt {
namespace {

double relative_step(DifferenceScheme scheme, double x) {
  const double eps = std::numeric_limits<double>::epsilon();
  const double c = scheme == DifferenceScheme::forward ? std::sqrt(eps) : std::cbrt(eps);
  return c * std::max(1.0, std::abs(x));
}

// Column 0 is x; then one column per coordinate (forward) or two (central: high, then low).
Population difference_points(const Bounds& bounds, ConstVectorRef x, DifferenceScheme scheme) {
  const Eigen::Index n = x.size();
  const Eigen::Index per_coordinate = scheme == DifferenceScheme::forward ? 1 : 2;
  Population points = x.replicate(1, 1 + per_coordinate * n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double h = relative_step(scheme, x[i]);
    if (scheme == DifferenceScheme::forward) {
      points(i, 1 + i) = x[i] + h <= bounds.upper[i] ? x[i] + h : x[i] - h;
    } else {
      points(i, 1 + 2 * i) = std::min(x[i] + h, bounds.upper[i]);
      points(i, 2 + 2 * i) = std::max(x[i] - h, bounds.lower[i]);
    }
  }
  return points;
}

}  // namespace

double finite_difference_gradient(Evaluator& evaluator, const Bounds& bounds, ConstVectorRef x,
                                  DifferenceScheme scheme, VectorRef gradient) {
  const Population points = difference_points(bounds, x, scheme);
  const Vector costs = evaluator.evaluate_batch(points);
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const bool forward = scheme == DifferenceScheme::forward;
    const Eigen::Index high = forward ? 1 + i : 1 + 2 * i;
    const double low_cost = forward ? costs[0] : costs[2 + 2 * i];
    const double low_x = forward ? x[i] : points(i, 2 + 2 * i);
    const double spacing = points(i, high) - low_x;
    // A variable whose bounds coincide cannot move: its partial derivative does not matter.
    gradient[i] = spacing != 0.0 ? (costs[high] - low_cost) / spacing : 0.0;
  }
  return costs[0];
}

}  // namespace columba::nlopt
