#pragma once
// The bridge from NLopt's C callback to the run: every call goes through the context's evaluator,
// so it is counted, budgeted and checked (NaN, infinity) like any other evaluation.
//
// Nothing may be thrown through NLopt's C code. The first exception from the problem (or from the
// evaluator's checks) is stored, NLopt is told to stop (nlopt_force_stop) and solve() rethrows it
// once nlopt_optimize has returned: a failing objective is reported, never swallowed.
//
// Trace: a row (Context::end_iteration) each time a call improves the best cost, not one per
// call; a refinement makes thousands of calls and would swamp the result files with rows that
// repeat the same best cost. The run's iteration count is therefore the number of improving calls.

#include <exception>
#include <limits>

#include <nlopt.h>

#include "columba/context.hpp"
#include "columba/problem.hpp"
#include "finite_difference.hpp"

namespace columba::nlopt {

// Where an LD_ method's gradient comes from; LN_ methods never ask for one.
enum class GradientSource { analytic, forward, central };

class Objective {
 public:
  Objective(const Problem& problem, Context& context, GradientSource source)
      : problem_(problem), context_(context), source_(source) {}

  // The signature of nlopt_func; `self` is the Objective.
  static double call(unsigned n, const double* x, double* gradient, void* self);

  // The optimiser that stop() interrupts; set before nlopt_optimize.
  void attach(nlopt_opt optimizer) { optimizer_ = optimizer; }
  // True when this objective interrupted NLopt (a budget, an observer or an exception).
  bool interrupted() const { return interrupted_; }
  void rethrow_if_failed() const {
    if (error_) std::rethrow_exception(error_);
  }

 private:
  double value(ConstVectorRef x, double* gradient);
  double gradient_value(ConstVectorRef x, double* gradient);
  void record_progress();
  void stop();

  const Problem& problem_;
  Context& context_;
  GradientSource source_;
  nlopt_opt optimizer_ = nullptr;
  std::exception_ptr error_;
  bool interrupted_ = false;
  double recorded_best_ = std::numeric_limits<double>::infinity();
};

}  // namespace columba::nlopt
