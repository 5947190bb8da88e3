#include "columba/context.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace columba {

namespace {

double scaled_distance(ConstVectorRef a, ConstVectorRef b, const Vector& width) {
  const Vector scaled = (a - b).cwiseQuotient(width.cwiseMax(1e-300));
  return std::sqrt(scaled.squaredNorm() / static_cast<double>(std::max<Eigen::Index>(a.size(), 1)));
}

}  // namespace

std::vector<Eigen::Index> distinct_points(const Population& points, const Vector& costs,
                                          const Bounds& bounds, std::size_t count,
                                          const Vector& exclude, double min_distance) {
  std::vector<Eigen::Index> order(static_cast<std::size_t>(points.cols()));
  std::iota(order.begin(), order.end(), Eigen::Index{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](Eigen::Index i, Eigen::Index j) { return costs[i] < costs[j]; });
  const Vector width = bounds.upper - bounds.lower;
  std::vector<Eigen::Index> chosen;
  for (const Eigen::Index j : order) {
    if (chosen.size() >= count || !std::isfinite(costs[j])) break;
    const auto far_from = [&](ConstVectorRef other) {
      return scaled_distance(points.col(j), other, width) >= min_distance;
    };
    const auto far_from_column = [&](Eigen::Index c) { return far_from(points.col(c)); };
    if ((exclude.size() == 0 || far_from(exclude)) &&
        std::all_of(chosen.begin(), chosen.end(), far_from_column))
      chosen.push_back(j);
  }
  return chosen;
}

Context::Context(Evaluator& evaluator, Random& random, const Budget& budget,
                 std::vector<Observer*> observers)
    : evaluator_(evaluator), random_(random), budget_(budget), observers_(std::move(observers)) {}

std::optional<StopReason> Context::budget_stop() const {
  if (evaluator_.target_reached()) return StopReason::target;
  if (evaluator_.evaluations_spent()) return StopReason::evaluations;
  if (evaluator_.time_up()) return StopReason::seconds;
  if (budget_.iterations && iterations_ >= *budget_.iterations) return StopReason::iterations;
  if (observer_stop_) return StopReason::observer;
  return std::nullopt;
}

bool Context::next_iteration_allowed() { return !budget_stop().has_value(); }

void Context::end_iteration(std::int64_t population, const std::string& phase) {
  ++iterations_;
  trace_.push_back(
      {iterations_, evaluator_.evaluations(), evaluator_.best_cost(), population, phase});
  for (Observer* observer : observers_)
    if (!observer->on_iteration(trace_.back())) observer_stop_ = true;
}

void Context::keep_candidates(const Population& points, const Vector& costs, std::size_t count) {
  candidate_points_ = points;
  candidate_costs_ = costs;
  candidate_count_ = count;
}

Result Context::finish(StopReason solver_reason) {
  Result result;
  result.best_x = evaluator_.best_x();
  result.best_cost = evaluator_.best_cost();
  result.evaluations = evaluator_.evaluations();
  result.iterations = iterations_;
  result.seconds = evaluator_.elapsed_seconds();
  result.stop_reason = budget_stop().value_or(solver_reason);
  result.trace = trace_;
  if (candidate_count_ > 0) {
    for (const Eigen::Index j :
         distinct_points(candidate_points_, candidate_costs_, evaluator_.problem().bounds(),
                         candidate_count_, result.best_x)) {
      result.candidates.push_back(candidate_points_.col(j));
      result.candidate_costs.push_back(candidate_costs_[j]);
    }
  }
  return result;
}

}  // namespace columba
