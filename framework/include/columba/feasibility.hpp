#pragma once
// How a swarm compares points on a problem with a constrained form: the option
// constraint_handling that every bundled swarm declares, and the rule behind it.
//
//   penalty      the problem's cost, as evaluate() gives it (the paper's behaviour, bit for bit).
//   feasibility  Deb's rules (Deb 2000): a feasible point beats an infeasible one, two feasible
//                points compare by the objective f, two infeasible ones by their violation
//                v = Σ max(0, g_i − tolerance).
//   epsilon      Takahama and Sakai's ε-level comparison (2006): as feasibility, but a violation
//                up to ε counts as none. ε starts at the violation of the θ-th best point of the
//                first population (θ = 0.2·N) and falls as ε(t) = ε(0)·(1 − t/T_c)^cp until
//                t = T_c, then stays 0; T_c = epsilon_tc × the run's iterations, cp = epsilon_cp.
//
// Where a swarm needs one number per point (PIO's landmark weights), fitness() gives Deb's: f for
// a point within the level, and the worst such f of the population plus v for the others.

#include <cstdint>

#include "columba/evaluator.hpp"
#include "columba/export.hpp"
#include "columba/options.hpp"
#include "columba/solver.hpp"
#include "columba/types.hpp"

namespace columba {

enum class ConstraintHandling { penalty, feasibility, epsilon };

// Declares constraint_handling (default penalty), epsilon_cp and epsilon_tc.
COLUMBA_EXPORT OptionSet& declare_constraint_handling(OptionSet& options);

class COLUMBA_EXPORT FeasibilityRule {
 public:
  FeasibilityRule() = default;
  // Reads what declare_constraint_handling() declared.
  explicit FeasibilityRule(const Options& options);

  ConstraintHandling handling() const { return handling_; }
  // What the solver needs from the problem: a constrained form unless penalty.
  void add_requirements(Requirements& needs) const;
  std::string describe() const;  // "constraint_handling = epsilon (cp = 5, tc = 0.2)"

  // Evaluates a population: objectives and violations (penalty: the cost and 0).
  void evaluate(Evaluator& evaluator, const Population& population, VectorRef objectives,
                VectorRef violations) const;
  // True when (f_a, v_a) is strictly better than (f_b, v_b).
  bool better(double f_a, double v_a, double f_b, double v_b) const {
    const double a = v_a <= epsilon_ ? 0.0 : v_a, b = v_b <= epsilon_ ? 0.0 : v_b;
    return a != b ? a < b : f_a < f_b;
  }
  // The ε schedule: start() on the first population's violations, then set_iteration(t, T)
  // before each comparison of iteration t of T. Both do nothing unless handling is epsilon.
  void start(const Vector& violations);
  void set_iteration(std::int64_t t, std::int64_t total);
  double epsilon() const { return epsilon_; }

  // Deb's one number per point of a population (see above); penalty: the objectives.
  Vector fitness(const Vector& objectives, const Vector& violations) const;

 private:
  ConstraintHandling handling_ = ConstraintHandling::penalty;
  double cp_ = 5.0, tc_ = 0.2;
  double epsilon_start_ = 0.0, epsilon_ = 0.0;
};

}  // namespace columba
