#include "ceres_solver.hpp"

#include "columba/error.hpp"
#include "columba/options_summary.hpp"

namespace columba::ceres {

CeresSolver::CeresSolver(const MethodInfo& method, const Options& options)
    : options_(options), settings_(read_settings(method.method, options)) {}

std::string CeresSolver::extra_info() const {
  return describe_options(ceres::options(settings_.method), options_);
}

Requirements CeresSolver::requirements() const {
  Requirements needs;
  needs.start = true;
  needs.least_squares = is_least_squares(settings_.method);
  needs.gradient = !needs.least_squares;
  return needs;
}

Result CeresSolver::solve(const Problem& problem, const std::vector<Vector>& start,
                          Context& context) {
  // run_solver checks these before the run; a direct call gets the same refusal.
  check_requirements(*this, problem, !start.empty());
  if (start.front().size() != problem.dimension())
    throw usage_error("solver '" + name() + "' got a start point with " +
                      std::to_string(start.front().size()) + " entries; problem '" +
                      problem.name() + "' has dimension " + std::to_string(problem.dimension()));
  const Vector x = problem.bounds().clamp(start.front());
  const StopReason reason = is_least_squares(settings_.method)
                                ? solve_least_squares(settings_, problem, x, context)
                                : solve_line_search(settings_, problem, x, context);
  return context.finish(reason);
}

}  // namespace columba::ceres
