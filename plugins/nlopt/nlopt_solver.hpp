#pragma once
// One NLopt local algorithm as a Columba refiner: `nlopt:LN_BOBYQA`, `nlopt:LD_LBFGS`, ...
//
// The start (the first start point: the previous stage's best) is clamped into the bounds, and
// the bounds are always passed to NLopt. The run's budget becomes NLopt's own limits (maxeval
// from the evaluations left, maxtime from the seconds left, stopval from the target), and the
// objective interrupts NLopt as soon as the evaluator reports a budget spent, so a budget is
// honoured even when a finite-difference gradient makes one NLopt call cost 1 + 2D evaluations.
//
// NLopt's result codes become stop reasons: xtol/ftol/success -> converged, maxeval ->
// evaluations, maxtime -> seconds, stopval -> target, roundoff-limited -> roundoff_limited and
// failure -> failure, keeping the best point found either way (Context::finish takes it from the
// evaluator). Invalid arguments and out-of-memory are errors naming the solver.
//
// Options (LN_ and LD_ alike): xtol_rel, ftol_rel, ftol_abs, maxeval. LN_ methods add
// initial_step (a fraction of each variable's bound width); LD_ methods add gradient =
// auto | analytic | central | forward, where auto means analytic when the problem has a gradient
// and central differences otherwise. Each family declares only the options it reads, so a
// setting that would be ignored is an unknown-option error instead.
//
// Constrained methods add constraints = auto | explicit | penalty: explicit hands NLopt the
// problem's objective f and constraints g <= 0 (tolerance: the problem's), penalty the penalised
// cost as for any other method, and auto (the default) is explicit when the problem has a
// constrained form. The start of a local method with explicit constraints is first put in the
// problem's canonical form (uav_path sorts its waypoints, so the order constraints hold). ISRES
// is global: without a start it draws one uniformly in the bounds from the run's engine; it
// adds population (0: NLopt's 20·(D + 1)) and needs a budget, as it has no convergence test.
//
// Two more options shape the explicit constraints. constraint_margin tightens every row to
// g_i + margin <= 0, because NLopt's iterates meet a constraint only to its own accuracy and the
// problem's feasibility test is exact. screen (unset: off) hands NLopt only the rows with
// g_i >= −screen at the start: on a problem with many far-from-active rows (uav_path has one per
// check point, piece and threat) this makes every SLSQP iteration several times cheaper. The
// answer is then checked against every row; rows it violates join and the solve resumes from the
// best feasible point so far, so screening never returns a point that the full set refuses unless
// the budget ran out first.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "algorithms.hpp"
#include "columba/options.hpp"
#include "columba/solver.hpp"
#include "objective.hpp"

namespace columba::nlopt {

enum class ConstraintChoice { automatic, explicit_constraints, penalty };

struct Settings {
  double xtol_rel = 1e-8;
  double ftol_rel = 1e-10;
  double ftol_abs = 0.0;
  std::optional<std::int64_t> maxeval;                  // NLopt calls; unset: only the run's budget
  std::optional<double> initial_step;                   // LN_: fraction of the bound width
  GradientChoice gradient = GradientChoice::automatic;  // LD_
  ConstraintChoice constraints = ConstraintChoice::automatic;  // constrained methods
  std::int64_t population = 0;                                 // ISRES
  double constraint_margin = 1e-6;                             // explicit constraints
  std::optional<double> screen;                                // explicit constraints
};

class NloptSolver final : public Solver {
 public:
  static OptionSet options(const Algorithm& algorithm);
  NloptSolver(const Algorithm& algorithm, const Options& options);

  std::string name() const override { return "nlopt:" + algorithm_.name(); }
  std::string extra_info() const override;
  Requirements requirements() const override;
  Result solve(const Problem& problem, const std::vector<Vector>& start, Context& context) override;

 private:
  GradientChoice gradient_source(const Problem& problem) const;
  bool explicit_constraints(const Problem& problem) const;
  Vector initial_point(const Problem& problem, const std::vector<Vector>& start, Context& context,
                       bool canonical) const;
  void add_constraints(nlopt_opt optimizer, const Problem& problem, Objective& objective,
                       std::vector<int> rows) const;
  nlopt_result optimize(nlopt_opt optimizer, const Problem& problem, Context& context,
                        Objective& objective, bool constrained, Vector& x) const;
  void configure(nlopt_opt optimizer, const Problem& problem, Context& context) const;
  StopReason stop_reason(nlopt_result code, nlopt_opt optimizer) const;

  Algorithm algorithm_;
  Options options_;
  Settings settings_;
};

}  // namespace columba::nlopt
