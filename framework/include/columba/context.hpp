#pragma once
// What a run hands its solver: the evaluator, the random engine, the budget and the observers.
//
// The solver's loop has one shape:
//
//   while (context.next_iteration_allowed()) {
//     ... update the population, context.evaluator().evaluate(population, costs) ...
//     context.end_iteration(population_size, "map-compass");
//   }
//   return context.finish(StopReason::finished);
//
// end_iteration() appends a trace row, tells the observers and checks the iteration budget;
// finish() builds the Result from the evaluator's best point and reports the budget that stopped
// the run, if one did, in place of the solver's own reason.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "columba/budget.hpp"
#include "columba/evaluator.hpp"
#include "columba/observer.hpp"
#include "columba/random.hpp"
#include "columba/result.hpp"

namespace columba {

class Context {
 public:
  Context(Evaluator& evaluator, Random& random, const Budget& budget,
          std::vector<Observer*> observers = {});

  Evaluator& evaluator() { return evaluator_; }
  Random& random() { return random_; }
  const Budget& budget() const { return budget_; }

  // False once any budget is spent or an observer asked to stop; check it before each iteration.
  bool next_iteration_allowed();
  // Records the iteration just completed. population and phase go into the trace row.
  void end_iteration(std::int64_t population = 0, const std::string& phase = {});
  std::int64_t iterations() const { return iterations_; }

  // Lets a solver that does not iterate in the usual sense (a local method) name its stop reason;
  // finish() still prefers a budget that ran out.
  Result finish(StopReason solver_reason);

  const std::vector<TraceRow>& trace() const { return trace_; }

 private:
  std::optional<StopReason> budget_stop() const;

  Evaluator& evaluator_;
  Random& random_;
  Budget budget_;
  std::vector<Observer*> observers_;
  std::vector<TraceRow> trace_;
  std::int64_t iterations_ = 0;
  bool observer_stop_ = false;
};

}  // namespace columba
