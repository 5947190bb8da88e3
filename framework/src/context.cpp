#include "columba/context.hpp"

namespace columba {

Context::Context(Evaluator& evaluator, Random& random, const Budget& budget,
                 std::vector<Observer*> observers)
    : evaluator_(evaluator), random_(random), budget_(budget), observers_(std::move(observers)) {}

std::optional<StopReason> Context::budget_stop() const {
  if (evaluator_.target_reached()) return StopReason::target;
  if (evaluator_.evaluations_spent()) return StopReason::evaluations;
  if (evaluator_.time_up()) return StopReason::seconds;
  if (budget_.iterations && iterations_ >= *budget_.iterations) return StopReason::iterations;
  if (observer_stop_) return StopReason::observer;
  return std::nullopt;
}

bool Context::next_iteration_allowed() { return !budget_stop().has_value(); }

void Context::end_iteration(std::int64_t population, const std::string& phase) {
  ++iterations_;
  trace_.push_back({iterations_, evaluator_.evaluations(), evaluator_.best_cost(), population, phase});
  for (Observer* observer : observers_)
    if (!observer->on_iteration(trace_.back())) observer_stop_ = true;
}

Result Context::finish(StopReason solver_reason) {
  Result result;
  result.best_x = evaluator_.best_x();
  result.best_cost = evaluator_.best_cost();
  result.evaluations = evaluator_.evaluations();
  result.iterations = iterations_;
  result.seconds = evaluator_.elapsed_seconds();
  result.stop_reason = budget_stop().value_or(solver_reason);
  result.trace = trace_;
  return result;
}

}  // namespace columba
