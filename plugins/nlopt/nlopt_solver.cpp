#include "nlopt_solver.hpp"

#include <algorithm>
#include <limits>
#include <memory>
#include <sstream>

#include "columba/error.hpp"

namespace columba::nlopt {
namespace {

using OptimizerHandle = std::unique_ptr<nlopt_opt_s, decltype(&nlopt_destroy)>;

GradientChoice gradient_choice(const std::string& text) {
  if (text == "analytic") return GradientChoice::analytic;
  if (text == "central") return GradientChoice::central;
  if (text == "forward") return GradientChoice::forward;
  return GradientChoice::automatic;
}

const char* to_string(GradientChoice choice) {
  switch (choice) {
    case GradientChoice::analytic: return "analytic";
    case GradientChoice::central: return "central";
    case GradientChoice::forward: return "forward";
    case GradientChoice::automatic: break;
  }
  return "auto";
}

// A failed nlopt_set_* call means the plugin passed a bad value (options are validated before),
// so it is reported with NLopt's own message rather than ignored.
void expect_success(nlopt_result code, nlopt_opt optimizer, const std::string& solver,
                    const char* what) {
  if (code >= 0) return;
  const char* message = nlopt_get_errmsg(optimizer);
  throw Error(solver + ": NLopt refused the " + what + " (" + nlopt_result_to_string(code) +
              (message != nullptr ? std::string(": ") + message : std::string()) + ")");
}

Vector clamped_start(const Problem& problem, const std::vector<Vector>& start,
                     const std::string& solver) {
  if (start.empty() || start.front().size() != problem.dimension())
    throw usage_error("solver '" + solver + "' needs a start point with " +
                      std::to_string(problem.dimension()) + " entries for problem '" +
                      problem.name() + "'");
  return problem.bounds().clamp(start.front());
}

}  // namespace

OptionSet NloptSolver::options(const Algorithm& algorithm) {
  OptionSet set;
  set.real("xtol_rel", 1e-8, 0.0, std::nullopt, "stop when a step changes every x_i by less "
                                                "than this fraction of |x_i| (0: off)")
      .real("ftol_rel", 1e-10, 0.0, std::nullopt,
            "stop when a step changes the cost by less than this fraction of it (0: off)")
      .real("ftol_abs", 0.0, 0.0, std::nullopt,
            "stop when a step changes the cost by less than this (0: off)")
      .optional_integer("maxeval", 1, std::nullopt,
                        "at most this many objective calls (unset: only the run's budget)");
  if (algorithm.uses_gradient()) {
    set.choice("gradient", "auto", {"auto", "analytic", "central", "forward"},
               "where the gradient comes from: auto = analytic when the problem has one, "
               "central differences otherwise; differences count as evaluations");
  } else {
    set.optional_real("initial_step", Range{0.0, 1.0, true, false},
                      "first step as a fraction of each variable's bound width "
                      "(unset: NLopt's default)");
  }
  return set;
}

NloptSolver::NloptSolver(const Algorithm& algorithm, const Options& options)
    : algorithm_(algorithm) {
  settings_.xtol_rel = options.real("xtol_rel");
  settings_.ftol_rel = options.real("ftol_rel");
  settings_.ftol_abs = options.real("ftol_abs");
  if (options.has("maxeval")) settings_.maxeval = options.integer("maxeval");
  if (algorithm_.uses_gradient()) {
    settings_.gradient = gradient_choice(options.text("gradient"));
  } else if (options.has("initial_step")) {
    settings_.initial_step = options.real("initial_step");
  }
}

std::string NloptSolver::extra_info() const {
  std::ostringstream out;
  out << name() << ", xtol_rel = " << settings_.xtol_rel << ", ftol_rel = " << settings_.ftol_rel
      << ", ftol_abs = " << settings_.ftol_abs;
  if (settings_.maxeval) out << ", maxeval = " << *settings_.maxeval;
  if (algorithm_.uses_gradient()) out << ", gradient = " << to_string(settings_.gradient);
  if (settings_.initial_step) out << ", initial_step = " << *settings_.initial_step;
  return out.str();
}

Requirements NloptSolver::requirements() const {
  Requirements needs;
  needs.start = true;
  needs.gradient = algorithm_.uses_gradient() && settings_.gradient == GradientChoice::analytic;
  return needs;
}

GradientSource NloptSolver::gradient_source(const Problem& problem) const {
  switch (settings_.gradient) {
    case GradientChoice::analytic:
      if (!problem.has_gradient())
        throw usage_error("solver '" + name() + "' was asked for gradient = analytic, but problem '" +
                          problem.name() + "' has no gradient; use gradient = central or forward");
      return GradientSource::analytic;
    case GradientChoice::central: return GradientSource::central;
    case GradientChoice::forward: return GradientSource::forward;
    case GradientChoice::automatic: break;
  }
  return problem.has_gradient() ? GradientSource::analytic : GradientSource::central;
}

void NloptSolver::configure(nlopt_opt optimizer, const Problem& problem,
                            Context& context) const {
  const Bounds& bounds = problem.bounds();
  const std::string solver = name();
  expect_success(nlopt_set_lower_bounds(optimizer, bounds.lower.data()), optimizer, solver,
                 "lower bounds");
  expect_success(nlopt_set_upper_bounds(optimizer, bounds.upper.data()), optimizer, solver,
                 "upper bounds");
  expect_success(nlopt_set_xtol_rel(optimizer, settings_.xtol_rel), optimizer, solver, "xtol_rel");
  expect_success(nlopt_set_ftol_rel(optimizer, settings_.ftol_rel), optimizer, solver, "ftol_rel");
  expect_success(nlopt_set_ftol_abs(optimizer, settings_.ftol_abs), optimizer, solver, "ftol_abs");

  // NLopt counts calls, the evaluator counts evaluations; with differences a call costs more, so
  // this cap is loose and the objective's own check is what holds the budget exactly.
  // (NLopt reads maxeval = 0 as "no limit", hence at least 1.)
  std::optional<std::int64_t> calls = settings_.maxeval;
  if (context.budget().evaluations)
    calls = std::min(calls.value_or(context.evaluator().remaining()),
                     context.evaluator().remaining());
  if (calls) {
    const auto limit = std::clamp<std::int64_t>(*calls, 1, std::numeric_limits<int>::max());
    expect_success(nlopt_set_maxeval(optimizer, static_cast<int>(limit)), optimizer, solver,
                   "maxeval");
  }
  if (context.budget().seconds) {
    const double left = *context.budget().seconds - context.evaluator().elapsed_seconds();
    expect_success(nlopt_set_maxtime(optimizer, std::max(left, 1e-6)), optimizer, solver,
                   "maxtime");
  }
  if (context.budget().target)
    expect_success(nlopt_set_stopval(optimizer, *context.budget().target), optimizer, solver,
                   "stopval");
  if (settings_.initial_step) {
    const Vector step = *settings_.initial_step * (bounds.upper - bounds.lower);
    expect_success(nlopt_set_initial_step(optimizer, step.data()), optimizer, solver,
                   "initial_step");
  }
}

StopReason NloptSolver::stop_reason(nlopt_result code, nlopt_opt optimizer) const {
  switch (code) {
    case NLOPT_SUCCESS:
    case NLOPT_FTOL_REACHED:
    case NLOPT_XTOL_REACHED: return StopReason::converged;
    case NLOPT_STOPVAL_REACHED: return StopReason::target;
    case NLOPT_MAXEVAL_REACHED: return StopReason::evaluations;
    case NLOPT_MAXTIME_REACHED: return StopReason::seconds;
    case NLOPT_ROUNDOFF_LIMITED: return StopReason::roundoff_limited;
    case NLOPT_FAILURE: return StopReason::failure;
    // Only the objective forces a stop, for a spent budget (which Context::finish names) or an
    // observer's request.
    case NLOPT_FORCED_STOP: return StopReason::observer;
    default: break;
  }
  expect_success(code, optimizer, name(), "problem");
  return StopReason::failure;
}

Result NloptSolver::solve(const Problem& problem, const std::vector<Vector>& start,
                          Context& context) {
  const GradientSource source = gradient_source(problem);
  Vector x = clamped_start(problem, start, name());
  OptimizerHandle optimizer(nlopt_create(algorithm_.id, static_cast<unsigned>(x.size())),
                            &nlopt_destroy);
  if (!optimizer) throw Error(name() + ": NLopt could not create the optimiser");
  configure(optimizer.get(), problem, context);

  Objective objective(problem, context, source);
  objective.attach(optimizer.get());
  expect_success(nlopt_set_min_objective(optimizer.get(), &Objective::call, &objective),
                 optimizer.get(), name(), "objective");
  double cost = 0.0;
  const nlopt_result code = nlopt_optimize(optimizer.get(), x.data(), &cost);
  objective.rethrow_if_failed();
  objective.finish();
  return context.finish(stop_reason(code, optimizer.get()));
}

}  // namespace columba::nlopt
