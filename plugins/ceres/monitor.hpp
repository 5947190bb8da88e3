#pragma once
// What connects a Ceres solve to the run: the iteration callback and the guard around every call
// Ceres makes into the problem. Includes only Ceres' light headers (iteration_callback.h, types.h).
//
// - Ceres is not exception-safe, so nothing may be thrown through it: guard() runs a call into
//   the evaluator, stores the first exception and returns false ("could not evaluate"); the next
//   iteration callback aborts the solve and the solver rethrows once Ceres has returned.
// - A spent budget (evaluations, time, target), the iteration budget or an observer's request
//   aborts the solve at the end of the iteration; guard() refuses further evaluations at once.
// - Every Ceres iteration ends with Context::end_iteration, so the trace has a row per iteration
//   (Ceres iterations are few: max_iterations).
// - Residual calls do not update the evaluator's best point (a least-squares form may be a
//   surrogate of the cost), so for least squares the monitor evaluates the true cost of Ceres'
//   current point after every successful step (update_state_every_iteration) and once at the end.

#include <ceres/iteration_callback.h>
#include <ceres/types.h>

#include <algorithm>
#include <exception>

#include "columba/context.hpp"
#include "columba/result.hpp"
#include "settings.hpp"

namespace columba::ceres {

class RunMonitor final : public ::ceres::IterationCallback {
 public:
  // state: Ceres' parameter memory, whose true cost is evaluated after successful steps; null
  // when Ceres' own evaluations are already true costs (the line-search methods).
  RunMonitor(Context& context, const double* state, Eigen::Index dimension)
      : context_(context), state_(state), dimension_(dimension) {}

  ::ceres::CallbackReturnType operator()(const ::ceres::IterationSummary& summary) override;

  // Runs `call` (a call into the evaluator) for Ceres; false tells Ceres the point could not be
  // evaluated.
  template <class Call>
  bool guard(Call&& call) noexcept {
    if (error_ || context_.evaluator().exhausted()) return false;
    try {
      call();
      return true;
    } catch (...) {
      error_ = std::current_exception();
      return false;
    }
  }

  // The true cost of the state, unless that point was the last one evaluated.
  void evaluate_state();
  void rethrow_if_failed() const {
    if (error_) std::rethrow_exception(error_);
  }

 private:
  Context& context_;
  const double* state_;
  Eigen::Index dimension_;
  Vector last_evaluated_;
  std::exception_ptr error_;
};

// CONVERGENCE -> converged; NO_CONVERGENCE (max_iterations or the time limit) -> finished, with
// Context::finish naming a spent time budget; FAILURE -> failure; a callback abort (USER_FAILURE,
// only ever the monitor's) -> observer, which finish() replaces by the budget that was spent.
StopReason stop_reason(::ceres::TerminationType type);

// Ceres' INFO and WARNING lines off, once per process, unless the host program set glog up
// itself (then its settings stand).
void quiet_logging();

// The fields Solver::Options and GradientProblemSolver::Options share, set from the settings,
// the run's time budget and the monitor.
template <class CeresOptions>
void apply_common(const Settings& settings, Context& context, RunMonitor& monitor,
                  CeresOptions& options) {
  options.max_num_iterations = settings.max_iterations;
  options.function_tolerance = settings.function_tolerance;
  options.gradient_tolerance = settings.gradient_tolerance;
  options.parameter_tolerance = settings.parameter_tolerance;
  options.minimizer_progress_to_stdout = settings.verbose;
  options.logging_type = settings.verbose ? ::ceres::PER_MINIMIZER_ITERATION : ::ceres::SILENT;
  if (context.budget().seconds)
    options.max_solver_time_in_seconds =
        std::max(0.0, *context.budget().seconds - context.evaluator().elapsed_seconds());
  options.update_state_every_iteration = true;
  options.callbacks.push_back(&monitor);
}

}  // namespace columba::ceres
