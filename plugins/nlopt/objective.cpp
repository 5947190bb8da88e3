#include "objective.hpp"

#include <cmath>

#include <Eigen/Core>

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

double Objective::value(ConstVectorRef x, double* gradient) {
  if (!context_.next_iteration_allowed()) {
    stop();
    return std::numeric_limits<double>::infinity();
  }
  const double cost = gradient == nullptr ? context_.evaluator().evaluate(x)
                                          : gradient_value(x, gradient);
  record_progress(false);
  // The budget may have run out during this call (a finite-difference gradient is 1 + 2D
  // evaluations); stopping now keeps NLopt from stepping along a gradient made of +inf.
  if (context_.evaluator().exhausted()) stop();
  return cost;
}

double Objective::gradient_value(ConstVectorRef x, double* gradient) {
  Eigen::Map<Vector> g(gradient, x.size());
  Evaluator& evaluator = context_.evaluator();
  switch (source_) {
    case GradientSource::analytic:
      return evaluator.evaluate_with_gradient(x, g);
    case GradientSource::forward:
      return finite_difference_gradient(evaluator, problem_.bounds(), x,
                                        DifferenceScheme::forward, g);
    case GradientSource::central:
      break;
  }
  return finite_difference_gradient(evaluator, problem_.bounds(), x, DifferenceScheme::central,
                                    g);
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
