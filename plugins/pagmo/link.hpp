#pragma once
// The one adapter between pagmo and a run: our problem as a pagmo user-defined problem (UDP) and a
// user-defined batch fitness evaluator (UDBFE), both calling through a Link to the run's Context.
//
// Every evaluation pagmo asks for goes through the run's Evaluator, so it is counted, budgeted,
// checked for NaN and remembered as the run's best exactly as our own solvers' are; the batch
// evaluator hands whole generations to Evaluator::evaluate_batch, so our thread pool evaluates
// them. The Link also writes the trace: a row every `stride` evaluations (one generation).
//
// pagmo's algorithms run their loop inside evolve(), out of our reach. Two things must leave that
// loop early: a spent budget (or an observer's stop) and a fault (a NaN, a problem's exception).
// Both leave as an Interrupt thrown from the fitness call; a fault's own exception is kept and
// rethrown by the solver once evolve() has unwound, so it reaches the user untouched by pagmo.
//
// The constrained form: with `constrained`, the UDP returns [f, g_1..g_m] and declares m
// inequality constraints with the problem's tolerance; otherwise the problem's (penalised) cost.

#include <cstdint>
#include <exception>
#include <pagmo/problem.hpp>
#include <pagmo/threading.hpp>
#include <pagmo/types.hpp>
#include <string>
#include <utility>

#include "columba/context.hpp"
#include "columba/problem.hpp"

namespace columba::pagmo {

// Thrown through pagmo's evolve() to end it; never reaches the user.
struct Interrupt {};

class Link {
 public:
  Link(const Problem& problem, Context& context, bool constrained);

  const Problem& problem() const { return problem_; }
  bool constrained() const { return constrained_; }

  // One point, or a concatenation of points (pagmo's batch layout), through the evaluator.
  ::pagmo::vector_double fitness(const ::pagmo::vector_double& x);
  ::pagmo::vector_double batch_fitness(const ::pagmo::vector_double& xs);

  // From now on every `stride` evaluations end a trace row of `population`; the initial
  // population, evaluated before, is not a generation (our swarms' first row follows their first
  // move as well).
  void start_rows(std::int64_t stride, std::int64_t population);
  // The row of a generation cut short, if any evaluations remain unreported.
  void close_rows();
  std::int64_t evaluations_since_rows() const { return evaluated_ - rows_start_; }

  // The fault that interrupted evolve(), if one did.
  std::exception_ptr fault() const { return fault_; }

 private:
  template <class F>
  ::pagmo::vector_double guarded(F&& f);
  void before_evaluating();
  void counted(std::int64_t evaluations);

  const Problem& problem_;
  Context& context_;
  bool constrained_;
  Vector point_;        // one decision vector, reused
  Vector constraints_;  // g(x), reused
  std::int64_t evaluated_ = 0;
  std::int64_t rows_start_ = 0;
  std::int64_t stride_ = 0;  // 0: no rows yet
  std::int64_t since_row_ = 0;
  std::int64_t population_ = 0;
  std::exception_ptr fault_;
};

// The UDP. pagmo copies it into its problem and wants it default-constructible; the copies share
// the Link, which outlives them all (it lives in solve()).
class Udp {
 public:
  Udp() = default;
  explicit Udp(Link* link) : link_(link) {}

  ::pagmo::vector_double fitness(const ::pagmo::vector_double& x) const {
    return link_->fitness(x);
  }
  std::pair<::pagmo::vector_double, ::pagmo::vector_double> get_bounds() const;
  ::pagmo::vector_double::size_type get_nic() const;
  std::string get_name() const { return link_->problem().name(); }
  std::string get_extra_info() const { return link_->problem().extra_info(); }
  // Called from the run's thread only: pagmo never runs this problem in threads of its own.
  ::pagmo::thread_safety get_thread_safety() const { return ::pagmo::thread_safety::none; }

  Link* link() const { return link_; }

 private:
  Link* link_ = nullptr;
};

// The UDBFE. On our UDP it evaluates the batch through the Link; on any other problem (the
// penalised problem cstrs_self_adaptive wraps around ours) it calls that problem point by point,
// which reaches ours through its own fitness.
class Bfe {
 public:
  ::pagmo::vector_double operator()(const ::pagmo::problem& problem,
                                    const ::pagmo::vector_double& xs) const;
  std::string get_name() const { return "Columba's evaluator"; }
  ::pagmo::thread_safety get_thread_safety() const { return ::pagmo::thread_safety::none; }
};

}  // namespace columba::pagmo
