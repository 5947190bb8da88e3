#include "monitor.hpp"

#include <glog/logging.h>

#include <mutex>

namespace columba::ceres {

::ceres::CallbackReturnType RunMonitor::operator()(const ::ceres::IterationSummary& summary) {
  if (summary.iteration > 0 && summary.step_is_successful) evaluate_state();
  context_.end_iteration();
  if (error_ || !context_.next_iteration_allowed()) return ::ceres::SOLVER_ABORT;
  return ::ceres::SOLVER_CONTINUE;
}

void RunMonitor::evaluate_state() {
  if (state_ == nullptr) return;
  const Eigen::Map<const Vector> x(state_, dimension_);
  if (last_evaluated_.size() == x.size() && last_evaluated_ == x) return;
  last_evaluated_ = x;
  guard([&] { context_.evaluator().evaluate(ConstVectorRef(last_evaluated_)); });
}

StopReason stop_reason(::ceres::TerminationType type) {
  switch (type) {
    case ::ceres::CONVERGENCE:
    case ::ceres::USER_SUCCESS:
      return StopReason::converged;
    case ::ceres::NO_CONVERGENCE:
      return StopReason::finished;
    case ::ceres::USER_FAILURE:
      return StopReason::observer;
    case ::ceres::FAILURE:
      break;
  }
  return StopReason::failure;
}

void quiet_logging() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (!google::IsGoogleLoggingInitialized()) FLAGS_minloglevel = google::GLOG_ERROR;
  });
}

}  // namespace columba::ceres
