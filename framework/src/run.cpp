#include "columba/run.hpp"

#include <sstream>

#include "columba/context.hpp"
#include "columba/error.hpp"
#include "columba/evaluator.hpp"
#include "columba/random.hpp"

namespace columba {

namespace {

std::string seconds_ran_out(const Solver& solver, const Problem& problem, double seconds) {
  std::ostringstream out;
  out.precision(3);
  out << "solver '" << solver.name() << "' on problem '" << problem.name()
      << "': the time budget of " << seconds
      << " s ran out before its first evaluation (its set-up took longer); give more time or "
         "lower its sizes";
  return out.str();
}

}  // namespace

Result run_solver(const Problem& problem, Solver& solver, const std::vector<Vector>& start,
                  const RunSettings& settings) {
  check_requirements(solver, problem, !start.empty());
  for (const auto& x : start)
    if (x.size() != problem.dimension())
      throw usage_error("start point for solver '" + solver.name() + "' has " +
                        std::to_string(x.size()) + " entries; problem '" + problem.name() +
                        "' has dimension " + std::to_string(problem.dimension()));
  Evaluator evaluator(problem, settings.budget, settings.pool, settings.time_cost);
  Random random(settings.seed);
  Context context(evaluator, random, settings.budget, settings.observers);
  for (Observer* observer : settings.observers) observer->on_start(problem, solver.name());
  Result result;
  try {
    result = solver.solve(problem, start, context);
  } catch (const Error& e) {
    throw Error("solver '" + solver.name() + "' on problem '" + problem.name() + "': " + e.what(),
                e.kind());
  } catch (const std::exception& e) {
    throw Error("solver '" + solver.name() + "' on problem '" + problem.name() +
                "' failed: " + e.what());
  }
  if (result.best_x.size() == 0 && result.evaluations == 0 && evaluator.time_up())
    throw usage_error(seconds_ran_out(solver, problem, *settings.budget.seconds));
  if (result.best_x.size() == 0)
    throw Error("solver '" + solver.name() + "' found no point inside the bounds of problem '" +
                problem.name() + "' (" + std::to_string(result.evaluations) + " evaluations)");
  if (settings.time_cost) result.cost_seconds = evaluator.cost_seconds();
  for (Observer* observer : settings.observers) observer->on_finish(result);
  return result;
}

}  // namespace columba
