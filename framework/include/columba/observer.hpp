#pragma once
// Observers are the one extension point for traces, progress bars, logs and early stopping;
// solvers never print. An observer that returns false from on_iteration stops the run.

#include <string>

#include "columba/result.hpp"

namespace columba {

class Problem;

class Observer {
 public:
  virtual ~Observer() = default;
  virtual void on_start(const Problem& /*problem*/, const std::string& /*solver*/) {}
  // Called after every iteration with the row just appended to the trace. Return false to stop.
  virtual bool on_iteration(const TraceRow& /*row*/) { return true; }
  virtual void on_finish(const Result& /*result*/) {}
};

}  // namespace columba
