#pragma once
// The evaluator: the only way a solver reaches its problem's cost during a run. It counts
// evaluations, enforces the evaluation, time and target budgets, evaluates populations on the
// thread pool, checks every cost for NaN/inf, and remembers the best in-bounds point it has seen.
//
// The best point: feasible before infeasible, then the lower cost (evaluate()'s, also for
// constrained evaluations), ties keeping the earlier point. A constrained evaluation knows whether
// its point is feasible (every g_i <= the problem's tolerance); a plain evaluation knows only the
// cost and counts as feasible unless the cost is +inf, so on a penalised cost the ranking is
// exactly the cost's.
//
// Results never depend on the thread count: each column is evaluated independently into its own
// slot, and the best is updated afterwards in column order (ties keep the earlier column).
//
// Timing the problem's own work (opt-in, RunSettings::time_cost): the evaluator reads the clock
// around each call it makes into the problem (a batch once, around its whole parallel loop, not
// per column), and solvers time the problem's work they do outside it (a planner's calls into
// the path form) with a CostClock. Off by default: two clock reads (some 40 ns) would perturb a
// cost of 50 ns.

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>

#include "columba/budget.hpp"
#include "columba/problem.hpp"
#include "columba/thread_pool.hpp"
#include "columba/types.hpp"

namespace columba {

class Evaluator {
 public:
  // pool may be null (evaluate inline). The clock starts at construction. time_cost: time the
  // problem's work (see above).
  Evaluator(const Problem& problem, const Budget& budget, ThreadPool* pool, bool time_cost = false);

  const Problem& problem() const { return problem_; }
  // The run's thread pool (null: one thread), for solvers that parallelise work of their own
  // that is not an evaluation (a planner's search); results must not depend on its size.
  ThreadPool* pool() const { return pool_; }

  // One point. When no evaluation budget is left, returns +inf without evaluating.
  double evaluate(ConstVectorRef x);
  // The same for a Vector, which would otherwise match both this and the population overload.
  double evaluate(const Vector& x) { return evaluate(ConstVectorRef(x)); }
  // Every column of a D x N population, in parallel. When the budget allows only k < N more
  // evaluations, columns k..N-1 are not evaluated and get +inf.
  void evaluate_batch(const Population& population, VectorRef costs);
  Vector evaluate_batch(const Population& population);
  // Another name for evaluate_batch, kept so that plugins calling it keep building. A Vector
  // argument is a point (the overload above); an Eigen expression matches both, which is why the
  // batch has a name of its own.
  void evaluate(const Population& population, VectorRef costs) {
    evaluate_batch(population, costs);
  }
  Vector evaluate(const Population& population) { return evaluate_batch(population); }
  // Cost and gradient; counts as one evaluation. Requires problem().has_gradient().
  double evaluate_with_gradient(ConstVectorRef x, VectorRef gradient);
  // Least-squares residuals (and Jacobian, row-major, when not null); counts as one evaluation.
  // Residual calls do not update the best point: their sum of squares may be a surrogate. When no
  // evaluation budget is left, returns false without evaluating (residuals cannot be +inf, so the
  // refusal is the return value); the caller stops.
  bool residuals(ConstVectorRef x, VectorRef residuals, double* jacobian);

  // --- The constrained form (requires problem().has_constraints()) ---
  // f, g and the cost at one point, counted as one evaluation. When no evaluation budget is
  // left, returns +inf for both and fills constraints with +inf without evaluating.
  ConstrainedValue evaluate_constrained(ConstVectorRef x, VectorRef constraints);
  // The same with ∇f and the row-major Jacobian of g (requires has_constraint_derivatives()).
  ConstrainedValue evaluate_constrained_with_derivatives(ConstVectorRef x, VectorRef constraints,
                                                         VectorRef objective_gradient,
                                                         double* jacobian);
  // The same with the Jacobian's values at the entries of problem().constraint_jacobian_structure()
  // (values has the structure's size; requires has_constraint_derivatives()).
  ConstrainedValue evaluate_constrained_with_sparse_jacobian(ConstVectorRef x,
                                                             VectorRef constraints,
                                                             VectorRef objective_gradient,
                                                             VectorRef values);
  // Every column of a D x N population, in parallel like evaluate_batch(): the objectives
  // f and the violations Σ_i max(0, g_i − tolerance) (0 exactly when the column is feasible).
  // Columns beyond the budget get +inf for both.
  void evaluate_constrained_batch(const Population& population, VectorRef objectives,
                                  VectorRef violations);
  // Σ_i max(0, g_i − tolerance) of a constraint vector: 0 when it is feasible.
  double violation(ConstVectorRef constraints) const;

  // Counts evaluations that a solver made through a capability the evaluator does not see (a
  // planner scoring path segments through the problem's path form, one evaluation per W + 1
  // segments). Returns false, counting only what was left, when the budget cannot cover them.
  bool charge(std::int64_t evaluations);

  // --- Timing the problem's work ---
  // A scope whose wall time counts as the problem's work when the run times it; nothing
  // otherwise. Thread-safe: scopes open on several threads at once add up their threads' times
  // (the evaluator's own batches are timed once, on the calling thread).
  class CostClock {
   public:
    explicit CostClock(Evaluator& evaluator)
        : evaluator_(evaluator.time_cost_ ? &evaluator : nullptr) {
      if (evaluator_ != nullptr) start_ = std::chrono::steady_clock::now();
    }
    ~CostClock() {
      if (evaluator_ != nullptr)
        evaluator_->cost_ticks_.fetch_add((std::chrono::steady_clock::now() - start_).count(),
                                          std::memory_order_relaxed);
    }
    CostClock(const CostClock&) = delete;
    CostClock& operator=(const CostClock&) = delete;

   private:
    Evaluator* evaluator_;
    std::chrono::steady_clock::time_point start_;
  };
  bool times_cost() const { return time_cost_; }
  // Seconds spent in the problem's work so far; 0 when the run does not time it.
  double cost_seconds() const;

  std::int64_t evaluations() const { return evaluations_; }
  // Evaluations left in the budget (a large number when unlimited).
  std::int64_t remaining() const;
  double elapsed_seconds() const;

  // True once the evaluation budget is spent, the time is up or the target is reached.
  bool exhausted() const;
  // Which budget is exhausted, for the stop reason; only meaningful when exhausted().
  bool evaluations_spent() const;
  bool time_up() const;
  bool target_reached() const;

  // The best point evaluated so far inside the bounds (points outside, which some unconstrained
  // methods visit, never become the best). best_x() is empty before the first such evaluation;
  // on a problem that may return +inf, it may hold a point whose cost is +inf.
  double best_cost() const { return best_cost_; }
  const Vector& best_x() const { return best_x_; }
  // Whether the best point is feasible (see the rule above).
  bool best_feasible() const { return best_feasible_; }

 private:
  double checked(double cost, ConstVectorRef x) const;
  void check_constrained(ConstVectorRef constraints, ConstVectorRef x) const;
  // The checks and the best-point update after a constrained evaluation with derivatives.
  ConstrainedValue accept_derivatives(ConstrainedValue value, ConstVectorRef x,
                                      ConstVectorRef constraints, bool finite_derivatives);
  void consider(double cost, ConstVectorRef x, bool feasible);
  void consider(double cost, ConstVectorRef x) { consider(cost, x, !std::isinf(cost)); }
  void for_each_column(Eigen::Index k, const std::function<void(std::size_t)>& column);

  const Problem& problem_;
  Budget budget_;
  ThreadPool* pool_;
  std::chrono::steady_clock::time_point start_;
  bool time_cost_;
  std::atomic<std::chrono::steady_clock::rep> cost_ticks_{0};
  std::int64_t evaluations_ = 0;
  double best_cost_ = std::numeric_limits<double>::infinity();
  Vector best_x_;
  bool best_feasible_ = false;
  Eigen::MatrixXd constraint_scratch_;  // m x N, reused by evaluate_constrained_batch
};

}  // namespace columba
