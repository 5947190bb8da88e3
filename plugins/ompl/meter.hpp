#pragma once
// The run's budget as OMPL's callbacks see it. Every call a planner makes into the path form (a
// validity test, a segment cost) is charged as 1/(W + 1) of an evaluation, the lattice's rule: one
// evaluation is a whole path's worth of W + 1 such calls. One evaluation stays in reserve so that
// the path found can always be scored. stop() is the planner's termination condition: the
// evaluator's budgets (evaluations, time, target) or, for a run with neither a time nor an
// evaluation budget, a default planning time.
//
// OMPL may call back from a helper thread (PRM's solution checker runs beside its roadmap), so a
// mutex guards the evaluator, which is not thread-safe. The calls themselves are the problem's
// work: each is timed (the evaluator's CostClock, thread-safe) when the run times the cost.

#include <chrono>
#include <cstdint>
#include <mutex>
#include <optional>

#include "columba/evaluator.hpp"

namespace columba::ompl {

class Meter {
 public:
  // calls_per_evaluation: W + 1. default_seconds: the planning time when the run's budget has
  // neither seconds nor evaluations.
  Meter(Evaluator& evaluator, const Budget& budget, std::int64_t calls_per_evaluation,
        double default_seconds);

  void charge(std::int64_t calls = 1);
  bool stop();
  // Path-form calls so far, charged or not.
  std::int64_t calls() const;
  // The run's evaluator, for the CostClock around each call into the path form.
  Evaluator& evaluator() const { return evaluator_; }

 private:
  mutable std::mutex mutex_;
  Evaluator& evaluator_;
  const std::int64_t per_evaluation_;
  std::int64_t calls_ = 0;
  std::int64_t unpaid_ = 0;  // calls not yet charged as a whole evaluation
  bool spent_ = false;       // the reserve was reached
  // The default planning time, in seconds from start_: compared as a double, so that any
  // positive value means what it says (1e308 s: no limit in practice), where a deadline
  // time_point would overflow the clock's integer ticks.
  std::chrono::steady_clock::time_point start_;
  std::optional<double> default_seconds_;
};

}  // namespace columba::ompl
