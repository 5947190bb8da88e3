#include "columba/solver.hpp"

#include <string>
#include <vector>

#include "columba/error.hpp"
#include "columba/path.hpp"

namespace columba {

Solver::~Solver() = default;

void check_requirements(const Solver& solver, const Problem& problem, bool has_start) {
  const Requirements needs = solver.requirements();
  std::vector<std::string> missing;
  if (needs.gradient && !problem.has_gradient()) missing.push_back("a gradient");
  if (needs.least_squares && !problem.has_least_squares())
    missing.push_back("a least-squares form (residuals)");
  if (needs.constraints && !problem.has_constraints())
    missing.push_back("a constrained form (objective and constraints g(x) <= 0)");
  if (needs.constraint_derivatives && !problem.has_constraint_derivatives())
    missing.push_back("derivatives of its constraints");
  const PathForm* path = problem.path_form();
  if (needs.path && path == nullptr)
    missing.push_back("a path form (start, goal, workspace, waypoints <-> decision vector)");
  if (needs.path_decomposition && path != nullptr && !path->decomposes())
    missing.push_back("a cost that decomposes into segment terms");
  if (!missing.empty()) {
    std::string what = missing.front();
    for (std::size_t i = 1; i + 1 < missing.size(); ++i) what += ", " + missing[i];
    if (missing.size() > 1) what += " and " + missing.back();
    throw usage_error("solver '" + solver.name() + "' needs " + what + ", which problem '" +
                      problem.name() + "' does not provide");
  }
  if (needs.start && !has_start)
    throw usage_error("solver '" + solver.name() +
                      "' is a local method and needs a start point: put a global solver before it "
                      "in a pipeline, e.g. \"pso -> " +
                      solver.name() + "\"");
}

}  // namespace columba
