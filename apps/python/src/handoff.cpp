#include "handoff.hpp"

#include <utility>

namespace columba::python {

Eigen::MatrixXd Handoff::request(Eigen::Ref<const Population> points) {
  std::unique_lock lock(mutex_);
  if (cancelled_) throw HandoffCancelled();
  asked_ = points;
  state_ = State::asking;
  changed_.notify_all();
  changed_.wait(lock, [this] { return state_ == State::answered || cancelled_; });
  if (cancelled_) throw HandoffCancelled();
  state_ = State::running;
  return std::move(values_);
}

void Handoff::finish(std::exception_ptr error) {
  const std::lock_guard lock(mutex_);
  error_ = std::move(error);
  state_ = State::finished;
  changed_.notify_all();
}

void Handoff::wait() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return state_ == State::asking || state_ == State::finished; });
}

bool Handoff::finished() const {
  const std::lock_guard lock(mutex_);
  return state_ == State::finished;
}

std::exception_ptr Handoff::error() const {
  const std::lock_guard lock(mutex_);
  return error_;
}

Population Handoff::asked() const {
  const std::lock_guard lock(mutex_);
  return state_ == State::asking ? asked_ : Population();
}

void Handoff::answer(Eigen::MatrixXd values) {
  const std::lock_guard lock(mutex_);
  values_ = std::move(values);
  state_ = State::answered;
  changed_.notify_all();
}

void Handoff::cancel() {
  const std::lock_guard lock(mutex_);
  cancelled_ = true;
  changed_.notify_all();
}

}  // namespace columba::python
