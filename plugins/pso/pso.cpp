// PSO: global-best particle swarm with Clerc's constriction (docs/spec.md §1.1).
//
//   V = w V + c1 r1 (Xp - X) + c2 r2 (Xg - X),  |V| <= vmax,  X = clip(X + V)
//
// This is the model solver plugin: one class, its declared options, and one solve() that follows
// the Context loop. Every random number is drawn here, on the calling thread and in a fixed order
// (particle by particle, a block of D numbers at a time), and the swarm is evaluated as one batch,
// so a seed gives the same run for any thread count. The move's loop runs over one particle's
// contiguous column with no calls and no branches, so it vectorises.

#include <algorithm>
#include <limits>
#include <optional>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include "columba/error.hpp"
#include "columba/feasibility.hpp"
#include "columba/memory.hpp"
#include "columba/plugin.hpp"
#include "columba/vector_math.hpp"

namespace columba::pso {
namespace {

class Pso final : public Solver {
 public:
  static OptionSet options() {
    OptionSet set;
    set.integer("population", 150, 2, 1e6, "swarm size N")
        .optional_integer("iterations", 1, 1e7,
                          "moves after the initial swarm (N x (iterations + 1) evaluations); "
                          "unset: 200, or until the run's evaluation or time budget if it has one")
        .real("w", 0.7298, 0.0, 1.0, "inertia weight (Clerc's constriction factor)")
        .real("c1", 1.49618, 0.0, 4.0, "cognitive weight: pull towards the particle's own best")
        .real("c2", 1.49618, 0.0, 4.0, "social weight: pull towards the swarm's best")
        .real("vmax_fraction", 0.5, Range::left_open(0.0, 1.0),
              "velocity limit per coordinate, as a fraction of the bounds' width");
    return declare_constraint_handling(set);
  }

  explicit Pso(const Options& options)
      : population_(options.integer("population")),
        iterations_(options.has("iterations") ? std::optional(options.integer("iterations"))
                                              : std::nullopt),
        w_(options.real("w")),
        c1_(options.real("c1")),
        c2_(options.real("c2")),
        vmax_fraction_(options.real("vmax_fraction")),
        rule_(options) {}

  std::string name() const override { return "pso"; }
  std::string extra_info() const override {
    std::ostringstream out;
    out << "N = " << population_ << ", "
        << (iterations_ ? std::to_string(*iterations_) : std::string("default"))
        << " iterations, w = " << w_ << ", c1 = " << c1_ << ", c2 = " << c2_
        << ", vmax = " << vmax_fraction_ << " x width";
    if (rule_.handling() != ConstraintHandling::penalty) out << ", " << rule_.describe();
    return out.str();
  }
  Requirements requirements() const override {
    Requirements needs;
    rule_.add_requirements(needs);
    return needs;
  }

  Result solve(const Problem& problem, const std::vector<Vector>& start,
               Context& context) override {
    const Bounds& bounds = problem.bounds();
    // Positions, velocities and personal bests: three D x N matrices, and six vectors of N.
    require_memory(static_cast<double>(population_) * (24.0 * bounds.dimension() + 48),
                   "population = " + std::to_string(population_) +
                       " (D = " + std::to_string(bounds.dimension()) + ")");
    const Vector vmax = vmax_fraction_ * (bounds.upper - bounds.lower);
    FeasibilityRule rule = rule_;
    Swarm swarm = initial_swarm(bounds, vmax, context.random());
    rule.evaluate(context.evaluator(), swarm.x, swarm.cost, swarm.violation);
    admit_start(swarm, start, bounds, context.evaluator(), rule);
    rule.start(swarm.violation);
    remember_bests(swarm, rule);
    const std::int64_t iterations = iterations_.value_or(default_iterations(context.budget()));
    for (std::int64_t t = 1; t <= iterations && context.next_iteration_allowed(); ++t) {
      move(swarm, bounds, vmax, context.random());
      rule.evaluate(context.evaluator(), swarm.x, swarm.cost, swarm.violation);
      rule.set_iteration(t, planned_iterations(context.budget()));
      remember_bests(swarm, rule);
      context.end_iteration(population_);
    }
    context.keep_candidates(swarm.best_x, swarm.best_cost);
    return context.finish(StopReason::finished);
  }

 private:
  struct Swarm {
    Population x, v, best_x;           // D x N: positions, velocities, personal bests
    Vector cost, best_cost;            // the objective (penalty: the problem's cost)
    Vector violation, best_violation;  // 0 under penalty
    Eigen::Index leader = 0;           // column of the global best in best_x
    Vector r1, r2;                     // one particle's draws, kept so moves allocate nothing
  };

  // PSO's constant coefficients give it no schedule to finish: unless told a number of
  // iterations, it flies until the run's budget, or the paper's 200 iterations without one.
  static std::int64_t default_iterations(const Budget& budget) {
    if (budget.evaluations || budget.seconds) return std::numeric_limits<std::int64_t>::max();
    return 200;
  }

  // For the ε schedule, which needs to know where the run ends: the iterations asked for, or
  // those an evaluation budget pays for, or the paper's 200.
  std::int64_t planned_iterations(const Budget& budget) const {
    if (iterations_) return *iterations_;
    if (budget.evaluations) return std::max<std::int64_t>(*budget.evaluations / population_, 1);
    return 200;
  }

  // The initial swarm is uniform in the bounds. docs/spec.md §1.1 leaves the initial velocity open:
  // we draw it uniformly in [-vmax, vmax], the common choice. Per particle: a block of D positions,
  // then a block of D velocities.
  Swarm initial_swarm(const Bounds& bounds, const Vector& vmax, Random& random) const {
    Swarm s;
    const Eigen::Index dimension = bounds.dimension();
    s.x.resize(dimension, population_);
    s.v.resize(dimension, population_);
    for (Eigen::Index j = 0; j < population_; ++j) {
      random.uniform(block(s.x.col(j)));
      random.uniform(block(s.v.col(j)));
      s.x.col(j) = bounds.lower + (bounds.upper - bounds.lower).cwiseProduct(s.x.col(j));
      s.v.col(j) = -vmax + 2.0 * vmax.cwiseProduct(s.v.col(j));
    }
    s.cost.resize(population_);
    s.violation = Vector::Zero(population_);
    s.best_x = s.x;
    s.best_cost = Vector::Constant(population_, std::numeric_limits<double>::infinity());
    s.best_violation = Vector::Constant(population_, std::numeric_limits<double>::infinity());
    s.r1.resize(dimension);
    s.r2.resize(dimension);
    return s;
  }

  template <typename Column>
  static std::span<double> block(Column&& column) {
    return {column.data(), static_cast<std::size_t>(column.size())};
  }

  // A pipeline's start points take the places of the worst initial particles, so the swarm keeps
  // the previous stage's answer and most of its own diversity.
  void admit_start(Swarm& s, const std::vector<Vector>& start, const Bounds& bounds,
                   Evaluator& evaluator, const FeasibilityRule& rule) const {
    const auto count = std::min<Eigen::Index>(static_cast<Eigen::Index>(start.size()), population_);
    if (count == 0) return;
    Population points(bounds.dimension(), count);
    for (Eigen::Index k = 0; k < count; ++k) points.col(k) = bounds.clamp(start[k]);
    Vector costs(count), violations(count);
    rule.evaluate(evaluator, points, costs, violations);
    for (Eigen::Index k = 0; k < count; ++k) {
      const Eigen::Index worst = worst_of(s, rule);
      s.x.col(worst) = points.col(k);
      s.cost(worst) = costs(k);
      s.violation(worst) = violations(k);
    }
  }

  // The first of the worst (penalty: Eigen's maxCoeff, the first largest cost).
  static Eigen::Index worst_of(const Swarm& s, const FeasibilityRule& rule) {
    Eigen::Index worst = 0;
    for (Eigen::Index j = 1; j < s.cost.size(); ++j)
      if (rule.better(s.cost(worst), s.violation(worst), s.cost(j), s.violation(j))) worst = j;
    return worst;
  }

  // Per particle: a block of D draws r1, then a block of D draws r2.
  void move(Swarm& s, const Bounds& bounds, const Vector& vmax, Random& random) const {
    const Coefficients k{w_, c1_, c2_, vmax.data(), bounds.lower.data(), bounds.upper.data()};
    for (Eigen::Index j = 0; j < population_; ++j) {
      random.uniform(block(s.r1));
      random.uniform(block(s.r2));
      step(s.x.rows(), k, s.x.col(j).data(), s.v.col(j).data(), s.best_x.col(j).data(),
           s.best_x.col(s.leader).data(), s.r1.data(), s.r2.data());
    }
  }

  struct Coefficients {
    double w, c1, c2;
    const double *vmax, *lower, *upper;
  };

  // One particle's move. A coordinate pushed outside the bounds is clipped and its velocity
  // zeroed; with selects for the branches, the loop vectorises.
  COLUMBA_VECTOR_CLONES static void step(Eigen::Index dimension, const Coefficients& k,
                                         double* __restrict x, double* __restrict v,
                                         const double* __restrict own,
                                         const double* __restrict leader,
                                         const double* __restrict r1, const double* __restrict r2) {
    const double w = k.w, c1 = k.c1, c2 = k.c2;
    const double* __restrict vmax = k.vmax, * __restrict lower = k.lower, * __restrict upper = k.upper;
    for (Eigen::Index i = 0; i < dimension; ++i) {
      const double pulled =
          w * v[i] + c1 * r1[i] * (own[i] - x[i]) + c2 * r2[i] * (leader[i] - x[i]);
      const double velocity = std::min(std::max(pulled, -vmax[i]), vmax[i]);
      const double moved = x[i] + velocity;
      const double inside = std::min(std::max(moved, lower[i]), upper[i]);
      v[i] = inside == moved ? velocity : 0.0;
      x[i] = inside;
    }
  }

  // Unevaluated particles (budget spent mid-batch) cost +inf and so never become a best. The
  // leader is the first of the best (penalty: Eigen's minCoeff).
  static void remember_bests(Swarm& s, const FeasibilityRule& rule) {
    for (Eigen::Index j = 0; j < s.x.cols(); ++j) {
      if (rule.better(s.cost(j), s.violation(j), s.best_cost(j), s.best_violation(j))) {
        s.best_cost(j) = s.cost(j);
        s.best_violation(j) = s.violation(j);
        s.best_x.col(j) = s.x.col(j);
      }
    }
    s.leader = 0;
    for (Eigen::Index j = 1; j < s.x.cols(); ++j)
      if (rule.better(s.best_cost(j), s.best_violation(j), s.best_cost(s.leader),
                      s.best_violation(s.leader)))
        s.leader = j;
  }

  std::int64_t population_;
  std::optional<std::int64_t> iterations_;
  double w_, c1_, c2_, vmax_fraction_;
  FeasibilityRule rule_;
};

}  // namespace
}  // namespace columba::pso

COLUMBA_PLUGIN(columba::solver_component<columba::pso::Pso>(
    "pso", "1.0.0", "Global-best particle swarm with Clerc's constriction (docs/spec.md §1.1)"))
