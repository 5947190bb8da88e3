#pragma once
// The meeting point of ask/tell: a solver's thread posts the points it wants evaluated and waits;
// the caller takes them (ask), supplies their values (tell) and waits in turn until the solver
// wants more or its run is over. One request at a time, so the solver's order of evaluations is
// exactly the one it would have calling the problem itself.

#include <condition_variable>
#include <exception>
#include <mutex>
#include <stdexcept>

#include "columba/types.hpp"

namespace columba::python {

// Thrown into the solver's thread when the caller abandons the run.
class HandoffCancelled : public std::runtime_error {
 public:
  HandoffCancelled() : std::runtime_error("the ask/tell run was abandoned") {}
};

class Handoff {
 public:
  // --- The solver's side ---
  // Posts points (one per column) and returns their values, one column per point, as the caller
  // gives them; throws HandoffCancelled once the caller has cancelled.
  Eigen::MatrixXd request(Eigen::Ref<const Population> points);
  // The run is over; `error` is what ended it, if it failed.
  void finish(std::exception_ptr error);

  // --- The caller's side ---
  // Waits until a request is posted or the run is over.
  void wait();
  bool finished() const;
  std::exception_ptr error() const;
  // The points of the request waiting for values (call after wait(), while not finished()).
  Population asked() const;
  // The values of the waiting request's points; the solver then runs on.
  void answer(Eigen::MatrixXd values);
  // Ends a run that is waiting or about to request: its request throws HandoffCancelled.
  void cancel();

 private:
  enum class State { running, asking, answered, finished };
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  State state_ = State::running;
  bool cancelled_ = false;
  Population asked_;
  Eigen::MatrixXd values_;
  std::exception_ptr error_;
};

}  // namespace columba::python
