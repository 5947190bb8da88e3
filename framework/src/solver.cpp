#include "columba/solver.hpp"

#include <string>
#include <vector>

#include "columba/error.hpp"

namespace columba {

Solver::~Solver() = default;

void check_requirements(const Solver& solver, const Problem& problem, bool has_start) {
  const Requirements needs = solver.requirements();
  std::vector<std::string> missing;
  if (needs.gradient && !problem.has_gradient()) missing.push_back("a gradient");
  if (needs.least_squares && !problem.has_least_squares())
    missing.push_back("a least-squares form (residuals)");
  if (!missing.empty()) {
    std::string what = missing.front();
    if (missing.size() > 1) what += " and " + missing.back();
    throw usage_error("solver '" + solver.name() + "' needs " + what + ", which problem '" +
                      problem.name() + "' does not provide");
  }
  if (needs.start && !has_start)
    throw usage_error("solver '" + solver.name() +
                      "' is a local method and needs a start point: put a global solver before it "
                      "in a pipeline, e.g. \"pso -> " + solver.name() + "\"");
}

}  // namespace columba
