#include "ceres_solver.hpp"

#include <sstream>

#include "columba/error.hpp"

namespace columba::ceres_plugin {

std::string CeresSolver::extra_info() const {
  std::ostringstream out;
  out << name() << ", max_iterations = " << settings_.max_iterations
      << ", function_tolerance = " << settings_.function_tolerance
      << ", gradient_tolerance = " << settings_.gradient_tolerance
      << ", parameter_tolerance = " << settings_.parameter_tolerance;
  if (is_least_squares(settings_.method))
    out << ", linear_solver = " << settings_.linear_solver
        << ", num_threads = " << settings_.num_threads;
  if (settings_.method == Method::dogleg) out << ", dogleg_type = " << settings_.dogleg_type;
  return out.str();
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

}  // namespace columba::ceres_plugin
