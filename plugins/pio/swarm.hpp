#pragma once
// The swarm of a pigeon-inspired run and the phases every variant shares: the initial population
// (uniform or chaotic, with a pipeline's start put in place of the worst), evaluation with greedy
// best bookkeeping, clipping to the bounds and the choice of the landmark survivors.
//
// Positions are D x n matrices, one column a pigeon. Every random number comes from the Random
// passed in, drawn on the calling thread pigeon by pigeon, a block of D numbers at a time (each
// move says which blocks in which order), so a seed fixes the run whatever the evaluator's thread
// count. The moves' loops run over one pigeon's contiguous column with no calls and no branches,
// so they vectorise.

#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "columba/context.hpp"
#include "columba/problem.hpp"
#include "columba/random.hpp"
#include "settings.hpp"

namespace columba::pio {

// Costs are the objective and violations 0 under the paper's penalty handling; with the option
// constraint_handling, the constrained form's f and violation, compared by `rule`.
struct Swarm {
  Population x;       // current positions X_i
  Vector cost;        // f(X_i)
  Vector violation;   // of X_i
  Population best_x;  // personal bests Xp_i
  Vector best_cost;   // f(Xp_i)
  Vector best_violation;
  Vector global_x;  // Xg, the best point of the run so far
  double global_cost = std::numeric_limits<double>::infinity();
  double global_violation = 0.0;
  Population velocity;   // V_i, PIO only (Eq. 7); the quantum variants keep none
  FeasibilityRule rule;  // the settings' rule, with its ε level
  // Scratch kept between iterations so the moves allocate nothing: one pigeon's random draws
  // (D x 3: a move draws up to three numbers per coordinate) and the mean of the personal bests.
  Population draws;
  Vector mean_best;

  Eigen::Index size() const { return x.cols(); }
};

// Columns of `count` points drawn uniformly in the bounds.
Population uniform_population(const Bounds& bounds, Eigen::Index count, Random& random);
// Eq. (17): X = X_min + u_n·(X_max − X_min) for the logistic sequence u_1..u_count (Eq. 16).
Population chaotic_population(const Bounds& bounds, Eigen::Index count, double mu, Random& random);

// Throws a usage error naming the solver and the problem when a bound is not finite (a swarm
// draws its start inside the box). The framework has checked the start points' dimension.
void check_inputs(const Problem& problem, const std::string& solver);
// Throws a usage error naming the options when the swarm (with its chaotic pool) would need more
// memory than this machine can give (columba/memory.hpp), before any of it is allocated.
void check_memory(const Settings& settings, const Problem& problem);

// The evaluated initial swarm: N uniform points, or the best N of chaotic_pool·N chaotic ones;
// then each start point (clipped to the bounds) replaces the worst member left, one by one.
// Every evaluation, the pool's and the starts' included, goes through the context's evaluator.
Swarm initial_swarm(const Settings& settings, const std::vector<Vector>& start, Context& context);

// Clips every column of `x` to the bounds.
void clip(Population& x, const Bounds& bounds);

// Column `column` of swarm.draws as a block to draw into, sized to the swarm's dimension.
std::span<double> draw_block(Swarm& swarm, Eigen::Index column);

// Evaluates swarm.x in one batch and updates the personal bests and Xg greedily (a strictly
// lower cost replaces; ties keep the incumbent).
void evaluate(Swarm& swarm, Context& context);

// Column indices sorted best first by the swarm's rule on its current points; ties keep index
// order.
std::vector<Eigen::Index> ranking(const Swarm& swarm);

// Keeps the `count` best pigeons by current cost (ties by index), in that order. Xg is kept.
void keep_best(Swarm& swarm, Eigen::Index count);

}  // namespace columba::pio
