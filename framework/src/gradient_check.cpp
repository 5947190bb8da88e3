#include "columba/gradient_check.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "columba/error.hpp"
#include "columba/evaluator.hpp"
#include "columba/finite_difference.hpp"

namespace columba {

GradientCheck check_gradient(const Problem& problem, ConstVectorRef x,
                             const GradientCheckOptions& options) {
  if (!problem.has_gradient())
    throw usage_error("check_gradient: problem '" + problem.name() + "' has no gradient");
  if (x.size() != problem.dimension())
    throw usage_error("check_gradient: the point has " + std::to_string(x.size()) +
                      " entries but problem '" + problem.name() + "' has dimension " +
                      std::to_string(problem.dimension()));
  if (!(options.step > 0) || !(options.tolerance >= 0))
    throw usage_error("check_gradient: step must be > 0 and tolerance >= 0");

  GradientCheck check;
  const Eigen::Index n = x.size();
  check.analytic = Vector::Zero(n);
  check.gradient_cost = problem.evaluate_with_gradient(x, check.analytic);
  check.numeric.resize(n);
  Evaluator evaluator(problem, Budget{}, nullptr);
  check.cost = finite_difference_gradient(
      evaluator, x, check.numeric,
      {.scheme = DifferenceScheme::central, .relative_step = options.step});

  const double scale = std::max(1.0, n > 0 ? check.numeric.cwiseAbs().maxCoeff() : 0.0);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double error = std::abs(check.analytic[i] - check.numeric[i]) / scale;
    if (!(error <= check.max_error)) {  // NaN counts as the worst
      check.max_error = std::isnan(error) ? INFINITY : error;
      check.worst = i;
    }
  }
  std::ostringstream message;
  message.precision(17);
  const double cost_gap = std::abs(check.gradient_cost - check.cost);
  const bool same_cost = cost_gap <= 1e-12 * std::max(1.0, std::abs(check.cost));
  if (!same_cost)
    message << "evaluate_with_gradient returned cost " << check.gradient_cost << " but evaluate "
            << check.cost << "; ";
  if (!(check.max_error <= options.tolerance))
    message << "gradient component " << check.worst << " is " << check.analytic[check.worst]
            << ", central differences give " << check.numeric[check.worst] << " (error "
            << check.max_error << " relative to " << scale << ", tolerance " << options.tolerance
            << ")";
  check.message = message.str();
  check.passed = check.message.empty();
  return check;
}

}  // namespace columba
