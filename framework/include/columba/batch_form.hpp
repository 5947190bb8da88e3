#pragma once
// The batch form (optional) of a problem that evaluates many points more cheaply at once than one
// by one: a vectorised cost, a cost written in Python (one call into the interpreter per
// population, not per point), a simulator or a lab driven from outside (ask/tell).
//
// A problem offers it by deriving from BatchForm as well as from Problem; the evaluator then
// makes one call per population (the columns the budget allows) instead of one per column, on
// its own thread: a problem with a batch form parallelises itself, if it can. A time budget is
// checked before the call, not between its columns. Every cost goes through the same checks and
// the same best-point rule, in column order, as one evaluated by evaluate(), so a batch gives
// the results of the columns' single evaluations.

#include <Eigen/Core>

#include "columba/export.hpp"
#include "columba/problem.hpp"
#include "columba/types.hpp"

namespace columba {

class COLUMBA_EXPORT BatchForm {
 public:
  virtual ~BatchForm();

  // Writes the cost of every column of points (dimension() x N) into costs (size N): what
  // evaluate() would give for each. Called from one thread at a time for a run.
  virtual void evaluate_batch(Eigen::Ref<const Population> points, VectorRef costs) const = 0;

  // The constrained form of a batch, for a problem with has_constraints(): f of each column into
  // objectives, its cost into costs and g into its column of constraints
  // (constraint_count() x N), as evaluate_constrained() would give them.
  virtual void evaluate_constrained_batch(Eigen::Ref<const Population> points, VectorRef objectives,
                                          VectorRef costs,
                                          Eigen::Ref<Eigen::MatrixXd> constraints) const = 0;
};

// The problem's batch form, or null when it has none.
COLUMBA_EXPORT const BatchForm* batch_form(const Problem& problem);

}  // namespace columba
