// ceres:lm and ceres:dogleg: one parameter block (the whole x) and one cost function wrapping the
// problem's residuals, solved by Ceres' trust-region minimiser with the bounds on the block.

#include <ceres/cost_function.h>
#include <ceres/problem.h>
#include <ceres/solver.h>

#include "ceres_solver.hpp"
#include "columba/error.hpp"
#include "monitor.hpp"

namespace columba::ceres {
namespace {

// Problem::residuals writes its Jacobian row-major, residual_count() x dimension(): exactly the
// layout Ceres asks of a single parameter block, so Ceres' buffer is passed straight through.
class ResidualCost final : public ::ceres::CostFunction {
 public:
  ResidualCost(const Problem& problem, Evaluator& evaluator, RunMonitor& monitor)
      : dimension_(problem.dimension()), evaluator_(evaluator), monitor_(monitor) {
    set_num_residuals(static_cast<int>(problem.residual_count()));
    mutable_parameter_block_sizes()->push_back(static_cast<int>(dimension_));
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    bool evaluated = false;  // false once the budget is spent: Ceres then stops
    const bool healthy = monitor_.guard([&] {
      const Eigen::Map<const Vector> x(parameters[0], dimension_);
      Eigen::Map<Vector> r(residuals, num_residuals());
      evaluated = evaluator_.residuals(x, r, jacobians != nullptr ? jacobians[0] : nullptr);
    });
    return healthy && evaluated;
  }

 private:
  Eigen::Index dimension_;
  Evaluator& evaluator_;
  RunMonitor& monitor_;
};

::ceres::Solver::Options solver_options(const Settings& settings, Context& context,
                                        RunMonitor& monitor) {
  ::ceres::Solver::Options options;
  apply_common(settings, context, monitor, options);
  options.minimizer_type = ::ceres::TRUST_REGION;
  options.trust_region_strategy_type =
      settings.method == Method::lm ? ::ceres::LEVENBERG_MARQUARDT : ::ceres::DOGLEG;
  // The names come from a validated choice, spelled as Ceres spells its enums.
  ::ceres::StringToLinearSolverType(settings.linear_solver, &options.linear_solver_type);
  ::ceres::StringToDoglegType(settings.dogleg_type, &options.dogleg_type);
  options.num_threads = settings.num_threads;
  return options;
}

}  // namespace

StopReason solve_least_squares(const Settings& settings, const Problem& problem, Vector x,
                               Context& context) {
  quiet_logging();
  Evaluator& evaluator = context.evaluator();
  RunMonitor monitor(context, x.data(), x.size());
  // The start's true cost first: the stage's best can then never be worse than its start, even
  // when the least-squares form is only a surrogate of the cost.
  monitor.evaluate_state();

  ::ceres::Problem ceres_problem;
  ceres_problem.AddResidualBlock(new ResidualCost(problem, evaluator, monitor), nullptr, x.data());
  const Bounds& bounds = problem.bounds();
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    ceres_problem.SetParameterLowerBound(x.data(), static_cast<int>(i), bounds.lower[i]);
    ceres_problem.SetParameterUpperBound(x.data(), static_cast<int>(i), bounds.upper[i]);
  }
  const ::ceres::Solver::Options options = solver_options(settings, context, monitor);
  std::string invalid;
  if (!options.IsValid(&invalid))
    throw Error("solver 'ceres:" + to_string(settings.method) +
                "': Ceres refused its options: " + invalid);
  ::ceres::Solver::Summary summary;
  ::ceres::Solve(options, &ceres_problem, &summary);
  monitor.evaluate_state();
  monitor.rethrow_if_failed();
  return stop_reason(summary.termination_type);
}

}  // namespace columba::ceres
