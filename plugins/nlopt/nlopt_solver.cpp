#include "nlopt_solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "columba/error.hpp"
#include "columba/memory.hpp"
#include "columba/options_summary.hpp"

namespace columba::nlopt {
namespace {

using OptimizerHandle = std::unique_ptr<nlopt_opt_s, decltype(&nlopt_destroy)>;

// A failed nlopt_set_* call means the plugin passed a bad value (options are validated before),
// so it is reported with NLopt's own message rather than ignored.
void expect_success(nlopt_result code, nlopt_opt optimizer, const std::string& solver,
                    const char* what) {
  if (code >= 0) return;
  const char* message = nlopt_get_errmsg(optimizer);
  throw Error(solver + ": NLopt refused the " + what + " (" + nlopt_result_to_string(code) +
              (message != nullptr ? std::string(": ") + message : std::string()) + ")");
}

// screen selects rows of explicit constraints; on the penalised cost it would do nothing.
Error screen_without_constraints(const std::string& why) {
  return usage_error("option 'screen' applies to explicit constraints only, and " + why +
                     ": drop 'screen' or set 'constraints' = explicit");
}

// The largest constraint_margin. The margin stands in for NLopt's own accuracy on a row (its
// iterates meet g <= 0 to about xtol_rel of the scale), and it is added to g and to the
// tolerance NLopt judges by: far above that accuracy it stops meaning a margin, and past the
// rows' own magnitude it swamps g (g + 1e300 is 1e300 for every g), leaving NLopt no constraint
// to follow.
constexpr double kMaxMargin = 1e-2;

}  // namespace

OptionSet NloptSolver::options(const Algorithm& algorithm) {
  OptionSet set;
  set.real("xtol_rel", 1e-8, 0.0, std::nullopt,
           "stop when a step changes every x_i by less "
           "than this fraction of |x_i| (0: off)")
      .real("ftol_rel", 1e-10, 0.0, std::nullopt,
            "stop when a step changes the cost by less than this fraction of it (0: off)")
      .real("ftol_abs", 0.0, 0.0, std::nullopt,
            "stop when a step changes the cost by less than this (0: off)")
      .optional_integer("maxeval", 1, 1e9,
                        "at most this many objective calls (unset: only the run's budget)");
  if (algorithm.uses_gradient()) {
    set.choice("gradient", GradientChoice::automatic,
               {{"auto", GradientChoice::automatic},
                {"analytic", GradientChoice::analytic},
                {"central", GradientChoice::central},
                {"forward", GradientChoice::forward}},
               "where the gradient comes from: auto = analytic when the problem has one, "
               "central differences otherwise; differences count as evaluations");
  } else {
    set.optional_real("initial_step", Range::left_open(0.0, 1.0),
                      "first step as a fraction of each variable's bound width "
                      "(unset: NLopt's default)");
  }
  if (algorithm.constrained) {
    set.choice("constraints", ConstraintChoice::automatic,
               {{"auto", ConstraintChoice::automatic},
                {"explicit", ConstraintChoice::explicit_constraints},
                {"penalty", ConstraintChoice::penalty}},
               "explicit: f and g <= 0 to NLopt; penalty: the penalised cost; auto: explicit "
               "when the problem has a constrained form")
        .real("constraint_margin", 1e-6, 0.0, kMaxMargin,
              "explicit constraints reach NLopt as g + margin <= 0, so its answers pass the "
              "problem's exact feasibility test; an allowance for NLopt's accuracy, not a "
              "clearance")
        .optional_real("screen", Range::at_least(0.0),
                       "explicit constraints: only rows with g >= -screen at the start reach "
                       "NLopt; violated rows join later (unset: every row)");
  }
  if (algorithm.global()) {
    set.integer("population", 0, 0, 1e6, "ISRES population (0: NLopt's default 20 (D + 1))");
  }
  return set;
}

NloptSolver::NloptSolver(const Algorithm& algorithm, const Options& options)
    : algorithm_(algorithm), options_(options) {
  settings_.xtol_rel = options.real("xtol_rel");
  settings_.ftol_rel = options.real("ftol_rel");
  settings_.ftol_abs = options.real("ftol_abs");
  if (options.has("maxeval")) settings_.maxeval = options.integer("maxeval");
  if (algorithm_.uses_gradient()) {
    settings_.gradient = options.choice<GradientChoice>("gradient");
  } else if (options.has("initial_step")) {
    settings_.initial_step = options.real("initial_step");
  }
  if (algorithm_.constrained) {
    settings_.constraints = options.choice<ConstraintChoice>("constraints");
    settings_.constraint_margin = options.real("constraint_margin");
    if (options.has("screen")) settings_.screen = options.real("screen");
    if (settings_.screen && settings_.constraints == ConstraintChoice::penalty)
      throw screen_without_constraints("'constraints' = penalty");
  }
  if (algorithm_.global()) settings_.population = options.integer("population");
}

std::string NloptSolver::extra_info() const {
  return describe_options(options(algorithm_), options_);
}

Requirements NloptSolver::requirements() const {
  Requirements needs;
  needs.start = !algorithm_.global();
  const bool explicit_asked = settings_.constraints == ConstraintChoice::explicit_constraints;
  needs.constraints = explicit_asked;
  needs.constraint_derivatives = explicit_asked && algorithm_.uses_gradient();
  needs.gradient = algorithm_.uses_gradient() && settings_.gradient == GradientChoice::analytic &&
                   !explicit_asked;
  return needs;
}

bool NloptSolver::explicit_constraints(const Problem& problem) const {
  if (!algorithm_.constrained) return false;
  switch (settings_.constraints) {
    case ConstraintChoice::explicit_constraints:
      return true;
    case ConstraintChoice::penalty:
      return false;
    case ConstraintChoice::automatic:
      break;
  }
  return problem.has_constraints() &&
         (!algorithm_.uses_gradient() || problem.has_constraint_derivatives());
}

Vector NloptSolver::initial_point(const Problem& problem, const std::vector<Vector>& start,
                                  Context& context, bool canonical) const {
  const Bounds& bounds = problem.bounds();
  if (start.empty()) {
    if (!algorithm_.global())
      throw usage_error("solver '" + name() + "' needs a start point for problem '" +
                        problem.name() + "'");
    Vector x(problem.dimension());
    for (Eigen::Index i = 0; i < x.size(); ++i)
      x[i] = context.random().uniform(bounds.lower[i], bounds.upper[i]);
    return x;
  }
  return bounds.clamp(canonical ? problem.canonical_point(start.front()) : start.front());
}

void NloptSolver::add_constraints(nlopt_opt optimizer, const Problem& problem, Objective& objective,
                                  std::vector<int> rows) const {
  const auto m = static_cast<unsigned>(rows.size());
  objective.use_constraints(algorithm_.uses_gradient(), settings_.constraint_margin,
                            std::move(rows));
  expect_success(nlopt_remove_inequality_constraints(optimizer), optimizer, name(), "constraints");
  // NLopt aims at g + margin <= 0 but judges its own best point by g <= tolerance, the
  // problem's test: so it returns the best point that is feasible for the problem.
  const std::vector<double> tolerance(m,
                                      problem.constraint_tolerance() + settings_.constraint_margin);
  expect_success(nlopt_add_inequality_mconstraint(optimizer, m, &Objective::constraints, &objective,
                                                  tolerance.data()),
                 optimizer, name(), "constraints");
}

GradientChoice NloptSolver::gradient_source(const Problem& problem) const {
  switch (settings_.gradient) {
    case GradientChoice::analytic:
      if (!problem.has_gradient())
        throw usage_error("solver '" + name() +
                          "' was asked for gradient = analytic, but problem '" + problem.name() +
                          "' has no gradient; use gradient = central or forward");
      return GradientChoice::analytic;
    case GradientChoice::central:
    case GradientChoice::forward:
      return settings_.gradient;
    case GradientChoice::automatic:
      break;
  }
  return problem.has_gradient() ? GradientChoice::analytic : GradientChoice::central;
}

void NloptSolver::configure(nlopt_opt optimizer, const Problem& problem, Context& context) const {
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
    calls =
        std::min(calls.value_or(context.evaluator().remaining()), context.evaluator().remaining());
  std::optional<int> limit;
  if (calls) {
    limit = static_cast<int>(std::clamp<std::int64_t>(*calls, 1, std::numeric_limits<int>::max()));
    expect_success(nlopt_set_maxeval(optimizer, *limit), optimizer, solver, "maxeval");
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
  if (algorithm_.global()) {
    if (!context.budget().evaluations && !context.budget().seconds && !settings_.maxeval)
      throw usage_error("solver '" + solver + "' has no convergence test and needs a budget: " +
                        "give --budget-evals, --budget-seconds or the option maxeval");
    // ISRES draws from NLopt's own generator: seeding it from the run's engine makes a seed give
    // the same run (NLopt keeps one generator per thread; a run is one thread's).
    nlopt_srand(static_cast<unsigned long>(context.random().bits()));
    if (settings_.population > 0)
      expect_success(nlopt_set_population(optimizer, static_cast<unsigned>(settings_.population)),
                     optimizer, solver, "population");
  }
  if (algorithm_.subsidiary) {
    // AUGLAG's subproblems are bound-constrained; their local method stops on the same
    // tolerances, and the outer budget limits both.
    OptimizerHandle local(nlopt_create(*algorithm_.subsidiary, problem.dimension()),
                          &nlopt_destroy);
    if (!local) throw Error(solver + ": NLopt could not create the local optimiser");
    expect_success(nlopt_set_xtol_rel(local.get(), settings_.xtol_rel), local.get(), solver,
                   "local xtol_rel");
    expect_success(nlopt_set_ftol_rel(local.get(), settings_.ftol_rel), local.get(), solver,
                   "local ftol_rel");
    // AUGLAG checks its own maxeval only between subproblems, each of which runs to the local
    // method's limit: the same limit keeps the first subproblem within the run's.
    if (limit)
      expect_success(nlopt_set_maxeval(local.get(), *limit), local.get(), solver, "local maxeval");
    expect_success(nlopt_set_local_optimizer(optimizer, local.get()), optimizer, solver,
                   "local optimiser");
  }
}

StopReason NloptSolver::stop_reason(nlopt_result code, nlopt_opt optimizer) const {
  switch (code) {
    case NLOPT_SUCCESS:
    case NLOPT_FTOL_REACHED:
    case NLOPT_XTOL_REACHED:
      return StopReason::converged;
    case NLOPT_STOPVAL_REACHED:
      return StopReason::target;
    case NLOPT_MAXEVAL_REACHED:
      return StopReason::evaluations;
    case NLOPT_MAXTIME_REACHED:
      return StopReason::seconds;
    case NLOPT_ROUNDOFF_LIMITED:
      return StopReason::roundoff_limited;
    case NLOPT_FAILURE:
      return StopReason::failure;
    // Only the objective forces a stop, for a spent budget (which Context::finish names) or an
    // observer's request.
    case NLOPT_FORCED_STOP:
      return StopReason::observer;
    default:
      break;
  }
  expect_success(code, optimizer, name(), "problem");
  return StopReason::failure;
}

namespace {

// The rows with g_i >= −screen (all rows without a screen), plus those already in `rows`.
std::vector<int> screened_rows(const Vector& g, std::optional<double> screen,
                               const std::vector<int>& rows) {
  std::vector<bool> keep(static_cast<std::size_t>(g.size()), false);
  for (const int row : rows) keep[static_cast<std::size_t>(row)] = true;
  std::vector<int> out;
  for (Eigen::Index i = 0; i < g.size(); ++i)
    if (keep[static_cast<std::size_t>(i)] || !screen || g[i] >= -*screen)
      out.push_back(static_cast<int>(i));
  return out;
}

}  // namespace

// One nlopt_optimize, or with explicit constraints as many as screening needs: each solve ends
// with a check of every row at its answer (one evaluation), and the rows it violates join. A
// solve that cannot move from its start at all is retried with the screen doubled: SLSQP may
// find no step it accepts while a row it cannot see blocks every one it tries.
nlopt_result NloptSolver::optimize(nlopt_opt optimizer, const Problem& problem, Context& context,
                                   Objective& objective, bool constrained, Vector& x) const {
  double value = 0.0;
  if (!constrained) return nlopt_optimize(optimizer, x.data(), &value);
  Evaluator& evaluator = context.evaluator();
  // Without a screen every row goes to NLopt, and the start needs no evaluation of its own.
  Vector g = Vector::Zero(problem.constraint_count());
  if (settings_.screen) evaluator.evaluate_constrained(x, g);
  std::optional<double> screen = settings_.screen;
  const Vector g_start = g;
  std::vector<int> rows = screened_rows(g, screen, {});
  for (;;) {
    const Vector from = x;
    add_constraints(optimizer, problem, objective, rows);
    configure(optimizer, problem, context);
    const nlopt_result code = nlopt_optimize(optimizer, x.data(), &value);
    objective.rethrow_if_failed();
    if (!screen || objective.interrupted() || evaluator.exhausted()) return code;
    const std::size_t before = rows.size();
    if (x == from && before < static_cast<std::size_t>(g.size())) {
      while (rows.size() == before && std::isfinite(*screen)) {
        *screen *= 2;
        rows = screened_rows(g_start, screen, rows);
      }
      if (rows.size() > before) continue;
      return code;  // no row is left to add (a NaN row never passes the screen)
    }
    evaluator.evaluate_constrained(x, g);
    // Rows near-active at the answer (every violated row among them) join those kept so far.
    rows = screened_rows(g, screen, rows);
    if (rows.size() == before) return code;
    // The next solve starts from the best feasible point so far, not from an answer that
    // violates the rows just added: from there SLSQP's first steps go where those rows were not
    // seen and it may never regain feasibility, which would leave the start as the result.
    if (evaluator.best_feasible() && evaluator.best_x().size() == x.size()) x = evaluator.best_x();
  }
}

Result NloptSolver::solve(const Problem& problem, const std::vector<Vector>& start,
                          Context& context) {
  const bool constrained = explicit_constraints(problem);
  if (settings_.screen && !constrained)
    throw screen_without_constraints(
        "'constraints' = auto on problem '" + problem.name() + "', which has no " +
        (problem.has_constraints() ? "constraint derivatives for this method"
                                   : "constrained form") +
        ", hands NLopt the penalised cost");
  const GradientChoice gradient = constrained ? GradientChoice::analytic : gradient_source(problem);
  if (algorithm_.global() && settings_.population > 0)  // ISRES: positions and steps, D each
    require_memory(static_cast<double>(settings_.population) *
                       (16.0 * static_cast<double>(problem.dimension()) + 20),
                   "population = " + std::to_string(settings_.population) +
                       " (D = " + std::to_string(problem.dimension()) + ")");
  Vector x = initial_point(problem, start, context, constrained);
  OptimizerHandle optimizer(nlopt_create(algorithm_.id, static_cast<unsigned>(x.size())),
                            &nlopt_destroy);
  if (!optimizer) throw Error(name() + ": NLopt could not create the optimiser");
  configure(optimizer.get(), problem, context);

  Objective objective(problem, context, gradient);
  objective.attach(optimizer.get());
  expect_success(nlopt_set_min_objective(optimizer.get(), &Objective::call, &objective),
                 optimizer.get(), name(), "objective");
  const nlopt_result code = optimize(optimizer.get(), problem, context, objective, constrained, x);
  objective.rethrow_if_failed();
  objective.finish();
  return context.finish(stop_reason(code, optimizer.get()));
}

}  // namespace columba::nlopt
