#pragma once
// What a run hands its solver: the evaluator, the random engine, the budget and the observers.
//
// The solver's loop has one shape:
//
//   while (context.next_iteration_allowed()) {
//     ... update the population, context.evaluator().evaluate_batch(population, costs) ...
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

// The `count` best columns of `points` by cost (ties keep column order) that are distinct: every
// pair, and each of them with `exclude` when it is not empty, differs by at least `min_distance`
// in the root mean square of the coordinate differences measured in bound widths (0.01: one per
// cent of the box). Infinite costs are never chosen.
// Returns the column indices.
std::vector<Eigen::Index> distinct_points(const Population& points, const Vector& costs,
                                          const Bounds& bounds, std::size_t count,
                                          const Vector& exclude = Vector(),
                                          double min_distance = 0.01);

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

  // Offers the points a solver ends with (a swarm's personal bests, say, with their costs) as
  // the result's candidates: the best distinct ones other than the best point, at most
  // `count` of them. Call before finish().
  void keep_candidates(const Population& points, const Vector& costs, std::size_t count = 16);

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
  Population candidate_points_;
  Vector candidate_costs_;
  std::size_t candidate_count_ = 0;
  std::int64_t iterations_ = 0;
  bool observer_stop_ = false;
};

}  // namespace columba
