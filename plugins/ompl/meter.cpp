#include "meter.hpp"

#include <algorithm>

namespace columba::ompl {

Meter::Meter(Evaluator& evaluator, const Budget& budget, std::int64_t calls_per_evaluation,
             double default_seconds)
    : evaluator_(evaluator),
      per_evaluation_(std::max<std::int64_t>(calls_per_evaluation, 1)),
      start_(std::chrono::steady_clock::now()) {
  if (!budget.seconds && !budget.evaluations) default_seconds_ = default_seconds;
}

void Meter::charge(std::int64_t calls) {
  const std::lock_guard<std::mutex> lock(mutex_);
  calls_ += calls;
  unpaid_ += calls;
  const std::int64_t due = unpaid_ / per_evaluation_;
  if (due == 0) return;
  unpaid_ %= per_evaluation_;
  const std::int64_t affordable = std::max<std::int64_t>(evaluator_.remaining() - 1, 0);
  evaluator_.charge(std::min(due, affordable));
  if (due > affordable) spent_ = true;
}

bool Meter::stop() {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (spent_ || evaluator_.exhausted() || evaluator_.remaining() <= 1) return true;
  return default_seconds_ &&
         std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count() >=
             *default_seconds_;
}

std::int64_t Meter::calls() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return calls_;
}

}  // namespace columba::ompl
