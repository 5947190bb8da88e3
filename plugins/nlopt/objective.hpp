#pragma once
// The bridge from NLopt's C callback to the run: every call goes through the context's evaluator,
// so it is counted, budgeted and checked (NaN, infinity) like any other evaluation.
//
// Nothing may be thrown through NLopt's C code. The first exception from the problem (or from the
// evaluator's checks) is stored, NLopt is told to stop (nlopt_force_stop) and solve() rethrows it
// once nlopt_optimize has returned: a failing objective is reported, never swallowed.
//
// Trace: a row (Context::end_iteration) when a call has lowered the best cost by at least 1% since
// the last row, and a last row at the end (finish()) if the best improved after it. One row per
// call would swamp the result files: BOBYQA on the 90-variable UAV problem makes ~18000 calls,
// half of them tiny improvements. A 1% resolution is finer than any convergence plot shows. The
// run's iteration count is therefore the number of trace rows, not of NLopt iterations.
//
// With explicit constraints, NLopt sees the problem's objective f and, through a second callback,
// its constraints g. NLopt asks for f and then g at the same point; the first call evaluates both
// (one evaluation, with their derivatives when the method uses them) and the second is served
// from that, so a point is counted once.

#include <nlopt.h>

#include <exception>
#include <limits>
#include <vector>

#include "columba/context.hpp"
#include "columba/problem.hpp"

namespace columba::nlopt {

// The option `gradient`: where an LD_ method's gradient comes from (LN_ methods never ask for
// one). analytic is the problem's own; central and forward are columba/finite_difference.hpp's
// schemes at their default steps, through the run's evaluator; automatic is analytic when the
// problem has a gradient and central otherwise, resolved before an Objective is made.
enum class GradientChoice { automatic, analytic, central, forward };

class Objective {
 public:
  // gradient: analytic, central or forward (automatic resolved).
  Objective(const Problem& problem, Context& context, GradientChoice gradient)
      : problem_(problem), context_(context), gradient_(gradient) {}

  // From now on evaluate the constrained form: call() returns f, constraints() gives
  // g_i + margin for the rows listed (all rows when empty).
  void use_constraints(bool derivatives, double margin, std::vector<int> rows);
  // g at the last point evaluated (all rows), for the screening check.
  const Vector& last_constraints() const { return cached_g_; }

  // The signature of nlopt_func; `self` is the Objective.
  static double call(unsigned n, const double* x, double* gradient, void* self);
  // The signature of nlopt_mfunc.
  static void constraints(unsigned m, double* result, unsigned n, const double* x, double* gradient,
                          void* self);

  // The optimiser that stop() interrupts; set before nlopt_optimize.
  void attach(nlopt_opt optimizer) { optimizer_ = optimizer; }
  // True when this objective interrupted NLopt (a budget, an observer or an exception).
  bool interrupted() const { return interrupted_; }
  // The closing trace row; call once nlopt_optimize has returned.
  void finish();
  void rethrow_if_failed() const {
    if (error_) std::rethrow_exception(error_);
  }

 private:
  double value(ConstVectorRef x, double* gradient);
  double gradient_value(ConstVectorRef x, double* gradient);
  // Evaluates the constrained form at x unless the cache already holds it.
  void evaluate_constrained(ConstVectorRef x);
  void record_progress(bool closing);
  void stop();

  const Problem& problem_;
  Context& context_;
  GradientChoice gradient_;
  nlopt_opt optimizer_ = nullptr;
  std::exception_ptr error_;
  bool interrupted_ = false;
  double recorded_best_ = std::numeric_limits<double>::infinity();

  // The constrained form's cache: the last point and what it gave.
  bool constrained_ = false, derivatives_ = false, cached_ = false;
  double margin_ = 0.0;
  std::vector<int> rows_;
  Vector cached_x_, cached_g_, cached_gradient_;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> cached_jacobian_;
  double cached_f_ = 0.0;
};

}  // namespace columba::nlopt
