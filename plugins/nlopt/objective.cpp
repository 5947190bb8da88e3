#include "objective.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "columba/finite_difference.hpp"

namespace columba::nlopt {

double Objective::call(unsigned n, const double* x, double* gradient, void* self) {
  auto& objective = *static_cast<Objective*>(self);
  try {
    return objective.value(Eigen::Map<const Vector>(x, n), gradient);
  } catch (...) {
    objective.error_ = std::current_exception();
    objective.stop();
    return std::numeric_limits<double>::infinity();
  }
}

void Objective::use_constraints(bool derivatives, double margin, std::vector<int> rows) {
  constrained_ = true;
  derivatives_ = derivatives;
  margin_ = margin;
  rows_ = std::move(rows);
  cached_ = false;
  const auto n = problem_.dimension(), m = problem_.constraint_count();
  cached_g_.resize(m);
  cached_gradient_.resize(n);
  if (derivatives) cached_jacobian_.resize(m, n);
}

void Objective::evaluate_constrained(ConstVectorRef x) {
  if (cached_ && x == cached_x_) return;
  Evaluator& evaluator = context_.evaluator();
  const ConstrainedValue value = derivatives_
                                     ? evaluator.evaluate_constrained_with_derivatives(
                                           x, cached_g_, cached_gradient_, cached_jacobian_.data())
                                     : evaluator.evaluate_constrained(x, cached_g_);
  cached_x_ = x;
  cached_f_ = value.objective;
  cached_ = true;
}

void Objective::constraints(unsigned m, double* result, unsigned n, const double* x,
                            double* gradient, void* self) {
  auto& objective = *static_cast<Objective*>(self);
  try {
    objective.evaluate_constrained(Eigen::Map<const Vector>(x, n));
    const auto& rows = objective.rows_;
    for (unsigned i = 0; i < m; ++i) {
      const Eigen::Index row = rows.empty() ? i : rows[i];
      result[i] = objective.cached_g_[row] + objective.margin_;
      if (gradient != nullptr)
        std::copy_n(objective.cached_jacobian_.row(row).data(), n,
                    gradient + static_cast<std::size_t>(i) * n);
    }
  } catch (...) {
    objective.error_ = std::current_exception();
    objective.stop();
    std::fill_n(result, m, std::numeric_limits<double>::infinity());
  }
}

double Objective::value(ConstVectorRef x, double* gradient) {
  if (!context_.next_iteration_allowed()) {
    stop();
    return std::numeric_limits<double>::infinity();
  }
  double cost = 0.0;
  if (constrained_) {
    evaluate_constrained(x);
    cost = cached_f_;
    if (gradient != nullptr) std::copy_n(cached_gradient_.data(), x.size(), gradient);
  } else {
    cost = gradient == nullptr ? context_.evaluator().evaluate(x) : gradient_value(x, gradient);
  }
  record_progress(false);
  // The budget may have run out during this call (a finite-difference gradient is 1 + 2D
  // evaluations); stopping now keeps NLopt from stepping along a gradient made of +inf.
  if (context_.evaluator().exhausted()) stop();
  return cost;
}

double Objective::gradient_value(ConstVectorRef x, double* gradient) {
  Eigen::Map<Vector> g(gradient, x.size());
  Evaluator& evaluator = context_.evaluator();
  switch (gradient_) {
    case GradientChoice::analytic:
      return evaluator.evaluate_with_gradient(x, g);
    case GradientChoice::forward:
      return finite_difference_gradient(evaluator, x, g, {.scheme = DifferenceScheme::forward});
    case GradientChoice::central:
    case GradientChoice::automatic:
      break;
  }
  return finite_difference_gradient(evaluator, x, g, {.scheme = DifferenceScheme::central});
}

void Objective::record_progress(bool closing) {
  // Relative to |best| so that negative costs are thinned alike; the first finite best always
  // makes a row (recorded_best_ starts at +inf).
  constexpr double kResolution = 0.01;
  const bool first = recorded_best_ == std::numeric_limits<double>::infinity();
  const double needed =
      closing || first ? recorded_best_ : recorded_best_ - kResolution * std::abs(recorded_best_);
  if (context_.evaluator().best_cost() < needed) {
    recorded_best_ = context_.evaluator().best_cost();
    context_.end_iteration();
  }
}

void Objective::finish() { record_progress(true); }

void Objective::stop() {
  interrupted_ = true;
  if (optimizer_ != nullptr) nlopt_force_stop(optimizer_);
}

}  // namespace columba::nlopt
