#pragma once
// Running one solver once on one problem: the evaluator, engine and context set up from a seed,
// a budget and a thread pool, and the observers told about it.

#include <cstdint>
#include <vector>

#include "columba/budget.hpp"
#include "columba/observer.hpp"
#include "columba/problem.hpp"
#include "columba/result.hpp"
#include "columba/solver.hpp"
#include "columba/thread_pool.hpp"

namespace columba {

struct RunSettings {
  std::uint64_t seed = 1;
  Budget budget;
  ThreadPool* pool = nullptr;  // null: evaluate on the calling thread
  std::vector<Observer*> observers;
  // Time the problem's own work (evaluator.hpp) into Result::cost_seconds. Off by default: the
  // clock reads around every call would perturb a cheap cost.
  bool time_cost = false;
};

// Checks the solver's requirements, then runs it. Exceptions from the problem or the solver
// propagate as Error naming the solver.
Result run_solver(const Problem& problem, Solver& solver, const std::vector<Vector>& start,
                  const RunSettings& settings);

}  // namespace columba
