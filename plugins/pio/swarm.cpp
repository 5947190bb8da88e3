#include "swarm.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "columba/error.hpp"
#include "columba/memory.hpp"
#include "columba/vector_math.hpp"

namespace columba::pio {

namespace {

Population from_unit(const Bounds& bounds, const Population& unit) {
  const Vector span = bounds.upper - bounds.lower;
  return (unit.array().colwise() * span.array()).colwise() + bounds.lower.array();
}

Population columns(const Population& matrix, const std::vector<Eigen::Index>& order,
                   Eigen::Index count) {
  Population kept(matrix.rows(), count);
  for (Eigen::Index j = 0; j < count; ++j) kept.col(j) = matrix.col(order[j]);
  return kept;
}

Vector entries(const Vector& vector, const std::vector<Eigen::Index>& order, Eigen::Index count) {
  Vector kept(count);
  for (Eigen::Index j = 0; j < count; ++j) kept[j] = vector[order[j]];
  return kept;
}

// The initial positions are their own personal bests; Xg is the first of the best.
void reset_bests(Swarm& swarm) {
  swarm.best_x = swarm.x;
  swarm.best_cost = swarm.cost;
  swarm.best_violation = swarm.violation;
  const Eigen::Index best = ranking(swarm).front();
  swarm.global_cost = swarm.cost[best];
  swarm.global_violation = swarm.violation[best];
  swarm.global_x = swarm.x.col(best);
}

// docs/spec.md §1.5 / the pipeline contract: a given start replaces the worst member of the
// population.
void put_starts(Swarm& swarm, const std::vector<Vector>& start, Context& context) {
  const auto count = std::min<Eigen::Index>(static_cast<Eigen::Index>(start.size()), swarm.size());
  if (count == 0) return;
  Population points(swarm.x.rows(), count);
  for (Eigen::Index j = 0; j < count; ++j) points.col(j) = start[static_cast<std::size_t>(j)];
  clip(points, context.evaluator().problem().bounds());
  Vector costs(count), violations(count);
  swarm.rule.evaluate(context.evaluator(), points, costs, violations);
  const std::vector<Eigen::Index> order = ranking(swarm);
  for (Eigen::Index j = 0; j < count; ++j) {
    const Eigen::Index worst = order[static_cast<std::size_t>(swarm.size() - 1 - j)];
    swarm.x.col(worst) = points.col(j);
    swarm.cost[worst] = costs[j];
    swarm.violation[worst] = violations[j];
  }
}

}  // namespace

Population uniform_population(const Bounds& bounds, Eigen::Index count, Random& random) {
  Population unit(bounds.dimension(), count);
  random.uniform(std::span(unit.data(), static_cast<std::size_t>(unit.size())));
  return from_unit(bounds, unit);
}

Population chaotic_population(const Bounds& bounds, Eigen::Index count, double mu, Random& random) {
  const Vector u1 = chaotic_seed(bounds.dimension(), [&random] { return random.uniform(); });
  return from_unit(bounds, logistic_sequence(u1, count, mu));
}

void check_inputs(const Problem& problem, const std::string& solver) {
  const Bounds& bounds = problem.bounds();
  if (!bounds.lower.allFinite() || !bounds.upper.allFinite())
    throw usage_error("solver '" + solver + "' draws its swarm inside the bounds, but problem '" +
                      problem.name() + "' has an infinite bound");
}

void check_memory(const Settings& settings, const Problem& problem) {
  // The chaotic pool's points exist three times while they are drawn (the logistic sequence, the
  // bounds' image, the swarm), then the swarm keeps positions, personal bests and velocities.
  const double n = static_cast<double>(settings.population);
  const double pool =
      settings.init == Init::chaotic ? static_cast<double>(settings.chaotic_pool) : 1;
  const double column = 8.0 * static_cast<double>(problem.dimension()) + 24;
  require_memory(column * n * (3 * pool + 3),
                 "population = " + std::to_string(settings.population) +
                     (pool > 1 ? ", chaotic_pool = " + std::to_string(settings.chaotic_pool) : "") +
                     " (D = " + std::to_string(problem.dimension()) + ")");
}

Swarm initial_swarm(const Settings& settings, const std::vector<Vector>& start, Context& context) {
  const Bounds& bounds = context.evaluator().problem().bounds();
  const Eigen::Index n = settings.population;
  Swarm swarm;
  swarm.rule = settings.constraints;
  swarm.x = settings.init == Init::chaotic ? chaotic_population(bounds, settings.chaotic_pool * n,
                                                                settings.mu, context.random())
                                           : uniform_population(bounds, n, context.random());
  swarm.cost.resize(swarm.x.cols());
  swarm.violation.resize(swarm.x.cols());
  swarm.rule.evaluate(context.evaluator(), swarm.x, swarm.cost, swarm.violation);
  swarm.rule.start(swarm.violation);
  if (swarm.size() > n) keep_best(swarm, n);  // docs/spec.md §1.4.1: the N best of the chaotic pool
  put_starts(swarm, start, context);
  reset_bests(swarm);
  return swarm;
}

COLUMBA_VECTOR_CLONES void clip(Population& x, const Bounds& bounds) {
  const double* __restrict lower = bounds.lower.data();
  const double* __restrict upper = bounds.upper.data();
  for (Eigen::Index i = 0; i < x.cols(); ++i) {
    double* __restrict column = x.col(i).data();
    for (Eigen::Index d = 0; d < x.rows(); ++d)
      column[d] = std::min(std::max(column[d], lower[d]), upper[d]);
  }
}

std::span<double> draw_block(Swarm& swarm, Eigen::Index column) {
  if (swarm.draws.rows() != swarm.x.rows() || swarm.draws.cols() < 3)
    swarm.draws.resize(swarm.x.rows(), 3);
  return {swarm.draws.col(column).data(), static_cast<std::size_t>(swarm.x.rows())};
}

void evaluate(Swarm& swarm, Context& context) {
  swarm.cost.resize(swarm.size());
  swarm.violation.resize(swarm.size());
  swarm.rule.evaluate(context.evaluator(), swarm.x, swarm.cost, swarm.violation);
  const FeasibilityRule& rule = swarm.rule;
  for (Eigen::Index i = 0; i < swarm.size(); ++i) {
    const double f = swarm.cost[i], v = swarm.violation[i];
    if (rule.better(f, v, swarm.best_cost[i], swarm.best_violation[i])) {
      swarm.best_cost[i] = f;
      swarm.best_violation[i] = v;
      swarm.best_x.col(i) = swarm.x.col(i);
    }
    if (rule.better(f, v, swarm.global_cost, swarm.global_violation)) {
      swarm.global_cost = f;
      swarm.global_violation = v;
      swarm.global_x = swarm.x.col(i);
    }
  }
}

std::vector<Eigen::Index> ranking(const Swarm& swarm) {
  std::vector<Eigen::Index> order(static_cast<std::size_t>(swarm.cost.size()));
  std::iota(order.begin(), order.end(), Eigen::Index{0});
  std::stable_sort(order.begin(), order.end(), [&swarm](Eigen::Index i, Eigen::Index j) {
    return swarm.rule.better(swarm.cost[i], swarm.violation[i], swarm.cost[j], swarm.violation[j]);
  });
  return order;
}

void keep_best(Swarm& swarm, Eigen::Index count) {
  const std::vector<Eigen::Index> order = ranking(swarm);
  swarm.x = columns(swarm.x, order, count);
  swarm.cost = entries(swarm.cost, order, count);
  swarm.violation = entries(swarm.violation, order, count);
  if (swarm.best_x.cols() > 0) swarm.best_x = columns(swarm.best_x, order, count);
  if (swarm.best_cost.size() > 0) swarm.best_cost = entries(swarm.best_cost, order, count);
  if (swarm.best_violation.size() > 0)
    swarm.best_violation = entries(swarm.best_violation, order, count);
  if (swarm.velocity.cols() > 0) swarm.velocity = columns(swarm.velocity, order, count);
}

}  // namespace columba::pio
