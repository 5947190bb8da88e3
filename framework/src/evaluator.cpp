#include "columba/evaluator.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <sstream>
#include <vector>

#include "columba/batch_form.hpp"
#include "columba/error.hpp"

namespace columba {

namespace {

std::string point_text(ConstVectorRef x) {
  std::ostringstream out;
  out.precision(17);
  out << "[";
  for (Eigen::Index i = 0; i < x.size(); ++i) out << (i ? ", " : "") << x[i];
  out << "]";
  return out.str();
}

// Runs one call into the problem, turning anything it throws into an Error naming the problem
// and the point, so a failing plugin is identified whichever thread hit it.
template <class Call>
auto guarded(const Problem& problem, ConstVectorRef x, Call&& call) {
  try {
    return call();
  } catch (const std::exception& e) {
    throw Error("problem '" + problem.name() + "' failed at x = " + point_text(x) + ": " +
                e.what());
  }
}

// One call into a problem's batch form, guarded like a single call; the message names the batch's
// size, as no one point is to blame.
template <class Call>
void guarded_batch(const Problem& problem, Eigen::Index size, Call&& call) {
  try {
    call();
  } catch (const std::exception& e) {
    throw Error("problem '" + problem.name() + "' failed on a batch of " + std::to_string(size) +
                " points: " + e.what());
  }
}

// Whether a batch may start under a time budget: as ColumnGate lets the first column through,
// a batch runs when the time is left or when it holds the run's first evaluation.
bool batch_may_start(const Evaluator& evaluator, bool timed) {
  return !timed || evaluator.evaluations() == 0 || !evaluator.time_up();
}

// A single call into the problem: guarded, and timed when the run times the cost. (A batch's
// columns are guarded one by one and timed together, in for_each_column.)
template <class Call>
auto timed(Evaluator& evaluator, const Problem& problem, ConstVectorRef x, Call&& call) {
  return guarded(problem, x, [&] {
    const Evaluator::CostClock clock(evaluator);
    return call();
  });
}

// A batch's columns under a time budget: a column whose turn comes once the time is up is
// skipped (left +inf and not counted), so that a batch, however large, outlasts the budget by a
// few evaluations per thread. The clock is read every kClockStride columns, as a cheap problem's
// cost is comparable to a clock read.
class ColumnGate {
 public:
  // A run's first evaluation always runs, so that a run has a point however short its time.
  ColumnGate(const Evaluator& evaluator, bool timed, Eigen::Index k)
      : evaluator_(evaluator),
        timed_(timed),
        first_(evaluator.evaluations() == 0),
        ran_(static_cast<std::size_t>(k), 1) {}

  // False, and the column marked as skipped, once the time is up.
  bool open(std::size_t j) {
    if (!timed_) return true;
    if (j % kClockStride == 0 && evaluator_.time_up()) late_.store(true, std::memory_order_relaxed);
    if ((first_ && j == 0) || !late_.load(std::memory_order_relaxed)) return true;
    ran_[j] = 0;
    return false;
  }
  bool ran(Eigen::Index j) const { return ran_[static_cast<std::size_t>(j)] != 0; }
  std::int64_t count() const { return std::count(ran_.begin(), ran_.end(), char{1}); }

 private:
  static constexpr std::size_t kClockStride = 16;
  const Evaluator& evaluator_;
  bool timed_;
  bool first_;
  std::vector<char> ran_;
  std::atomic<bool> late_{false};
};

}  // namespace

Evaluator::Evaluator(const Problem& problem, const Budget& budget, ThreadPool* pool, bool time_cost)
    : problem_(problem),
      budget_(budget),
      pool_(pool),
      start_(std::chrono::steady_clock::now()),
      time_cost_(time_cost) {}

double Evaluator::cost_seconds() const {
  const std::chrono::steady_clock::duration ticks(cost_ticks_.load(std::memory_order_relaxed));
  return std::chrono::duration<double>(ticks).count();
}

std::int64_t Evaluator::remaining() const {
  if (!budget_.evaluations) return std::numeric_limits<std::int64_t>::max() / 4;
  return std::max<std::int64_t>(0, *budget_.evaluations - evaluations_);
}

double Evaluator::elapsed_seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

bool Evaluator::evaluations_spent() const { return remaining() == 0; }
bool Evaluator::time_up() const { return budget_.seconds && elapsed_seconds() >= *budget_.seconds; }
bool Evaluator::target_reached() const { return budget_.target && best_cost_ <= *budget_.target; }
bool Evaluator::exhausted() const { return evaluations_spent() || target_reached() || time_up(); }

double Evaluator::checked(double cost, ConstVectorRef x) const {
  const bool legitimate_infinity =
      cost == std::numeric_limits<double>::infinity() && problem_.may_return_infinity();
  if (!std::isfinite(cost) && !legitimate_infinity)
    throw Error("problem '" + problem_.name() + "' returned " +
                (std::isnan(cost) ? "NaN" : "an infinite cost") + " at x = " + point_text(x) +
                (std::isinf(cost) && cost > 0
                     ? " (a problem may declare that +inf is legitimate: may_return_infinity())"
                     : ""));
  return cost;
}

// The first in-bounds point is kept even at +inf: on a problem where +inf is legitimate, a run
// that never leaves the infinite plateau still has a point to report (cost +inf, infeasible).
void Evaluator::consider(double cost, ConstVectorRef x, bool feasible) {
  const bool better = best_x_.size() == 0 || (feasible && !best_feasible_) ||
                      (feasible == best_feasible_ && cost < best_cost_);
  if (better && problem_.bounds().contains(x)) {
    best_cost_ = cost;
    best_x_ = x;
    best_feasible_ = feasible;
  }
}

void Evaluator::check_constrained(ConstVectorRef constraints, ConstVectorRef x) const {
  if (constraints.hasNaN())
    throw Error("problem '" + problem_.name() +
                "' returned a NaN constraint at x = " + point_text(x));
}

double Evaluator::violation(ConstVectorRef constraints) const {
  const double tolerance = problem_.constraint_tolerance();
  return (constraints.array() - tolerance).cwiseMax(0.0).sum();
}

ConstrainedValue Evaluator::evaluate_constrained(ConstVectorRef x, VectorRef constraints) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  if (remaining() == 0) {
    constraints.setConstant(inf);
    return {inf, inf};
  }
  ++evaluations_;
  ConstrainedValue value =
      timed(*this, problem_, x, [&] { return problem_.evaluate_constrained(x, constraints); });
  value.cost = checked(value.cost, x);
  value.objective = checked(value.objective, x);
  check_constrained(constraints, x);
  consider(value.cost, x, violation(constraints) == 0.0);
  return value;
}

ConstrainedValue Evaluator::evaluate_constrained_with_derivatives(ConstVectorRef x,
                                                                  VectorRef constraints,
                                                                  VectorRef objective_gradient,
                                                                  double* jacobian) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  const auto n = problem_.dimension(), m = problem_.constraint_count();
  if (remaining() == 0) {
    constraints.setConstant(inf);
    objective_gradient.setZero();
    if (jacobian != nullptr) std::fill_n(jacobian, n * m, 0.0);
    return {inf, inf};
  }
  ++evaluations_;
  ConstrainedValue value = timed(*this, problem_, x, [&] {
    return problem_.evaluate_constrained_with_derivatives(x, constraints, objective_gradient,
                                                          jacobian);
  });
  const bool finite_jacobian =
      jacobian == nullptr || Eigen::Map<const Vector>(jacobian, n * m).allFinite();
  return accept_derivatives(value, x, constraints,
                            objective_gradient.allFinite() && finite_jacobian);
}

ConstrainedValue Evaluator::evaluate_constrained_with_sparse_jacobian(ConstVectorRef x,
                                                                      VectorRef constraints,
                                                                      VectorRef objective_gradient,
                                                                      VectorRef values) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  if (remaining() == 0) {
    constraints.setConstant(inf);
    objective_gradient.setZero();
    values.setZero();
    return {inf, inf};
  }
  ++evaluations_;
  ConstrainedValue value = timed(*this, problem_, x, [&] {
    return problem_.evaluate_constrained_with_sparse_jacobian(x, constraints, objective_gradient,
                                                              values);
  });
  return accept_derivatives(value, x, constraints,
                            objective_gradient.allFinite() && values.allFinite());
}

ConstrainedValue Evaluator::accept_derivatives(ConstrainedValue value, ConstVectorRef x,
                                               ConstVectorRef constraints,
                                               bool finite_derivatives) {
  value.cost = checked(value.cost, x);
  value.objective = checked(value.objective, x);
  check_constrained(constraints, x);
  if (!finite_derivatives)
    throw Error(
        "problem '" + problem_.name() +
        "' returned a non-finite derivative of its constrained form at x = " + point_text(x));
  consider(value.cost, x, violation(constraints) == 0.0);
  return value;
}

void Evaluator::evaluate_constrained_batch(const Population& population, VectorRef objectives,
                                           VectorRef violations) {
  const auto n = population.cols();
  const auto k = static_cast<Eigen::Index>(std::min<std::int64_t>(n, remaining()));
  const auto m = problem_.constraint_count();
  if (constraint_scratch_.rows() != m || constraint_scratch_.cols() < n)
    constraint_scratch_.resize(m, n);
  Vector costs = Vector::Constant(n, std::numeric_limits<double>::infinity());
  objectives.setConstant(std::numeric_limits<double>::infinity());
  violations.setConstant(std::numeric_limits<double>::infinity());
  if (const BatchForm* batch = batch_form(problem_)) {
    if (k == 0 || !batch_may_start(*this, budget_.seconds.has_value())) return;
    auto g = constraint_scratch_.leftCols(k);
    guarded_batch(problem_, k, [&] {
      const CostClock clock(*this);
      batch->evaluate_constrained_batch(population.leftCols(k), objectives.head(k), costs.head(k),
                                        g);
    });
    evaluations_ += k;
    for (Eigen::Index j = 0; j < k; ++j) {
      const auto column = population.col(j);
      costs[j] = checked(costs[j], column);
      objectives[j] = checked(objectives[j], column);
      check_constrained(g.col(j), column);
      violations[j] = violation(g.col(j));
      consider(costs[j], column, violations[j] == 0.0);
    }
    return;
  }
  ColumnGate gate(*this, budget_.seconds.has_value(), k);
  auto evaluate_column = [&](std::size_t jj) {
    if (!gate.open(jj)) return;
    const auto j = static_cast<Eigen::Index>(jj);
    const auto column = population.col(j);
    auto g = constraint_scratch_.col(j);
    const ConstrainedValue value =
        guarded(problem_, column, [&] { return problem_.evaluate_constrained(column, g); });
    costs[j] = checked(value.cost, column);
    objectives[j] = checked(value.objective, column);
    check_constrained(g, column);
    violations[j] = violation(g);
  };
  for_each_column(k, evaluate_column);
  evaluations_ += gate.count();
  for (Eigen::Index j = 0; j < k; ++j)
    if (gate.ran(j)) consider(costs[j], population.col(j), violations[j] == 0.0);
}

// The columns 0..k-1 of a batch, on the pool when there is one, timed as one call.
void Evaluator::for_each_column(Eigen::Index k, const std::function<void(std::size_t)>& column) {
  const CostClock clock(*this);
  if (pool_ != nullptr) {
    pool_->parallel_for(static_cast<std::size_t>(k), column);
  } else {
    for (Eigen::Index j = 0; j < k; ++j) column(static_cast<std::size_t>(j));
  }
}

bool Evaluator::charge(std::int64_t evaluations) {
  const std::int64_t granted = std::min(evaluations, remaining());
  evaluations_ += granted;
  return granted == evaluations;
}

double Evaluator::evaluate(ConstVectorRef x) {
  if (remaining() == 0) return std::numeric_limits<double>::infinity();
  ++evaluations_;
  const double cost = checked(timed(*this, problem_, x, [&] { return problem_.evaluate(x); }), x);
  consider(cost, x);
  return cost;
}

void Evaluator::evaluate_batch(const Population& population, VectorRef costs) {
  const auto n = population.cols();
  const auto k = static_cast<Eigen::Index>(std::min<std::int64_t>(n, remaining()));
  costs.setConstant(std::numeric_limits<double>::infinity());
  if (const BatchForm* batch = batch_form(problem_)) {
    if (k == 0 || !batch_may_start(*this, budget_.seconds.has_value())) return;
    guarded_batch(problem_, k, [&] {
      const CostClock clock(*this);
      batch->evaluate_batch(population.leftCols(k), costs.head(k));
    });
    evaluations_ += k;
    for (Eigen::Index j = 0; j < k; ++j) {
      costs[j] = checked(costs[j], population.col(j));
      consider(costs[j], population.col(j));
    }
    return;
  }
  ColumnGate gate(*this, budget_.seconds.has_value(), k);
  auto evaluate_column = [&](std::size_t j) {
    if (!gate.open(j)) return;
    const auto column = population.col(static_cast<Eigen::Index>(j));
    costs[static_cast<Eigen::Index>(j)] =
        checked(guarded(problem_, column, [&] { return problem_.evaluate(column); }), column);
  };
  for_each_column(k, evaluate_column);
  evaluations_ += gate.count();
  for (Eigen::Index j = 0; j < k; ++j)
    if (gate.ran(j)) consider(costs[j], population.col(j));
}

Vector Evaluator::evaluate_batch(const Population& population) {
  Vector costs(population.cols());
  evaluate_batch(population, costs);
  return costs;
}

double Evaluator::evaluate_with_gradient(ConstVectorRef x, VectorRef gradient) {
  if (remaining() == 0) {
    gradient.setZero();
    return std::numeric_limits<double>::infinity();
  }
  ++evaluations_;
  const double cost = checked(
      timed(*this, problem_, x, [&] { return problem_.evaluate_with_gradient(x, gradient); }), x);
  if (!gradient.allFinite())
    throw Error("problem '" + problem_.name() +
                "' returned a non-finite gradient at x = " + point_text(x));
  consider(cost, x);
  return cost;
}

bool Evaluator::residuals(ConstVectorRef x, VectorRef residuals, double* jacobian) {
  if (remaining() == 0) return false;
  ++evaluations_;
  timed(*this, problem_, x, [&] { problem_.residuals(x, residuals, jacobian); });
  if (!residuals.allFinite())
    throw Error("problem '" + problem_.name() +
                "' returned non-finite residuals at x = " + point_text(x));
  return true;
}

}  // namespace columba
