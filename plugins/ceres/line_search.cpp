// ceres:lbfgs, ceres:bfgs and ceres:ncg: Ceres' GradientProblemSolver on the problem's cost and
// gradient. It knows no bounds, so the point it ends on is projected into them and evaluated;
// the evaluator keeps the best in-bounds point it saw, which is never worse than the start
// (evaluated first) or the projected end.

#include <ceres/first_order_function.h>
#include <ceres/gradient_problem.h>
#include <ceres/gradient_problem_solver.h>

#include "ceres_solver.hpp"
#include "columba/error.hpp"
#include "monitor.hpp"

namespace columba::ceres {
namespace {

class GradientCost final : public ::ceres::FirstOrderFunction {
 public:
  GradientCost(Eigen::Index dimension, Evaluator& evaluator, RunMonitor& monitor)
      : dimension_(dimension), evaluator_(evaluator), monitor_(monitor) {}

  bool Evaluate(const double* parameters, double* cost, double* gradient) const override {
    return monitor_.guard([&] {
      const Eigen::Map<const Vector> x(parameters, dimension_);
      if (gradient == nullptr) {
        *cost = evaluator_.evaluate(ConstVectorRef(x));
      } else {
        Eigen::Map<Vector> g(gradient, dimension_);
        *cost = evaluator_.evaluate_with_gradient(x, g);
      }
    });
  }
  int NumParameters() const override { return static_cast<int>(dimension_); }

 private:
  Eigen::Index dimension_;
  Evaluator& evaluator_;
  RunMonitor& monitor_;
};

::ceres::GradientProblemSolver::Options solver_options(const Settings& settings, Context& context,
                                                       RunMonitor& monitor) {
  ::ceres::GradientProblemSolver::Options options;
  apply_common(settings, context, monitor, options);
  switch (settings.method) {
    case Method::bfgs:
      options.line_search_direction_type = ::ceres::BFGS;
      break;
    case Method::ncg:
      options.line_search_direction_type = ::ceres::NONLINEAR_CONJUGATE_GRADIENT;
      break;
    default:
      options.line_search_direction_type = ::ceres::LBFGS;
      break;
  }
  return options;
}

}  // namespace

StopReason solve_line_search(const Settings& settings, const Problem& problem, Vector x,
                             Context& context) {
  quiet_logging();
  Evaluator& evaluator = context.evaluator();
  // Ceres' evaluations are true costs already: the monitor has no state to evaluate.
  RunMonitor monitor(context, nullptr, x.size());
  const ::ceres::GradientProblem gradient_problem(new GradientCost(x.size(), evaluator, monitor));
  const ::ceres::GradientProblemSolver::Options options =
      solver_options(settings, context, monitor);
  std::string invalid;
  if (!options.IsValid(&invalid))
    throw Error("solver 'ceres:" + to_string(settings.method) +
                "': Ceres refused its options: " + invalid);
  ::ceres::GradientProblemSolver::Summary summary;
  ::ceres::Solve(options, gradient_problem, x.data(), &summary);
  if (!problem.bounds().contains(x))
    monitor.guard([&] { evaluator.evaluate(ConstVectorRef(problem.bounds().clamp(x))); });
  monitor.rethrow_if_failed();
  return stop_reason(summary.termination_type);
}

}  // namespace columba::ceres
