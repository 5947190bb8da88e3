#include "columba/evaluator.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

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

}  // namespace

Evaluator::Evaluator(const Problem& problem, const Budget& budget, ThreadPool* pool)
    : problem_(problem), budget_(budget), pool_(pool), start_(std::chrono::steady_clock::now()) {}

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
  const bool legitimate_infinity = cost == std::numeric_limits<double>::infinity() &&
                                   problem_.may_return_infinity();
  if (!std::isfinite(cost) && !legitimate_infinity)
    throw Error("problem '" + problem_.name() + "' returned " + (std::isnan(cost) ? "NaN" : "an infinite cost") +
                " at x = " + point_text(x) +
                (std::isinf(cost) && cost > 0 ? " (a problem may declare that +inf is legitimate: may_return_infinity())" : ""));
  return cost;
}

// The first in-bounds point is kept even at +inf: on a problem where +inf is legitimate, a run
// that never leaves the infinite plateau still has a point to report (cost +inf, infeasible).
void Evaluator::consider(double cost, ConstVectorRef x) {
  if ((cost < best_cost_ || best_x_.size() == 0) && problem_.bounds().contains(x)) {
    best_cost_ = cost;
    best_x_ = x;
  }
}

double Evaluator::evaluate(ConstVectorRef x) {
  if (remaining() == 0) return std::numeric_limits<double>::infinity();
  ++evaluations_;
  const double cost = checked(guarded(problem_, x, [&] { return problem_.evaluate(x); }), x);
  consider(cost, x);
  return cost;
}

void Evaluator::evaluate(const Population& population, VectorRef costs) {
  const auto n = population.cols();
  const auto k = static_cast<Eigen::Index>(std::min<std::int64_t>(n, remaining()));
  costs.setConstant(std::numeric_limits<double>::infinity());
  auto evaluate_column = [&](std::size_t j) {
    const auto column = population.col(static_cast<Eigen::Index>(j));
    costs[static_cast<Eigen::Index>(j)] = checked(guarded(problem_, column, [&] { return problem_.evaluate(column); }), column);
  };
  if (pool_ != nullptr) {
    pool_->parallel_for(static_cast<std::size_t>(k), evaluate_column);
  } else {
    for (Eigen::Index j = 0; j < k; ++j) evaluate_column(static_cast<std::size_t>(j));
  }
  evaluations_ += k;
  for (Eigen::Index j = 0; j < k; ++j) consider(costs[j], population.col(j));
}

Vector Evaluator::evaluate(const Population& population) {
  Vector costs(population.cols());
  evaluate(population, costs);
  return costs;
}

double Evaluator::evaluate_with_gradient(ConstVectorRef x, VectorRef gradient) {
  if (remaining() == 0) {
    gradient.setZero();
    return std::numeric_limits<double>::infinity();
  }
  ++evaluations_;
  const double cost = checked(
      guarded(problem_, x, [&] { return problem_.evaluate_with_gradient(x, gradient); }), x);
  if (!gradient.allFinite())
    throw Error("problem '" + problem_.name() + "' returned a non-finite gradient at x = " +
                point_text(x));
  consider(cost, x);
  return cost;
}

void Evaluator::residuals(ConstVectorRef x, VectorRef residuals, double* jacobian) {
  ++evaluations_;
  guarded(problem_, x, [&] { problem_.residuals(x, residuals, jacobian); });
  if (!residuals.allFinite())
    throw Error("problem '" + problem_.name() + "' returned non-finite residuals at x = " +
                point_text(x));
}

}  // namespace columba
