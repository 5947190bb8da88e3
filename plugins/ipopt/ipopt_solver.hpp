#pragma once
// IPOPT (https://coin-or.github.io/Ipopt/) as a Columba refiner: `ipopt`, an interior-point method
// for large sparse constrained problems.
//
// On a problem with a constrained form and its derivatives, IPOPT minimises the objective f
// subject to g(x) + constraint_margin <= 0 and the bounds, with the constraint Jacobian in the
// problem's sparse structure (the dense one's entries where a problem offers no sparse form);
// on any other problem with a gradient, the cost under the bounds. Problems give no Hessian: IPOPT
// either takes Newton steps on the Lagrangian's Hessian formed from differences of its gradient
// (difference_hessian.hpp), a few evaluations per iteration on a problem that lists the
// Hessian's sparsity (columba/hessian_structure.hpp), or runs its limited-memory (L-BFGS)
// approximation, one evaluation per iteration but an iteration count that grows with the
// problem's size and conditioning. hessian_approximation = auto takes the differences where the
// problem lists a structure.
//
// The start is the previous stage's best, put in the problem's canonical form (uav_path sorts its
// waypoints, so the order constraints hold) and clamped into the bounds. Bounds are never
// relaxed (bound_relax_factor = 0) so that every point IPOPT evaluates lies inside them, where the
// evaluator can keep it as the best. The run's budget stops IPOPT through its intermediate
// callback (evaluations, seconds, iterations, target, an observer), and max_cpu_time is set to
// the seconds left as a backstop.
//
// IPOPT's statuses become stop reasons: solved or solved to an acceptable level -> converged,
// search direction too small -> roundoff_limited, maximum iterations -> iterations, a stop the
// adapter asked for -> observer (Context::finish names the budget when one ran out), anything
// else -> failure; the best point found is kept either way. Invalid options and IPOPT's
// internal errors are errors naming the solver.
//
// Options keep IPOPT's names and defaults: tol, the acceptable_* stop (acceptable_tol,
// acceptable_iter, acceptable_obj_change_tol: on a problem whose active rows are degenerate, a
// path that hugs the terrain at many check points, the barrier's last steps may crawl for
// hundreds of iterations at the optimum's cost, and an objective that stopped changing ends
// them), max_iter, hessian_approximation,
// limited_memory_max_history, mu_strategy, mu_init, linear_solver (the Debian build has MUMPS),
// print_level (0: IPOPT prints nothing; anything else goes to standard output, IPOPT's console),
// and constraint_margin as the NLopt refiners name it.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "columba/options.hpp"
#include "columba/solver.hpp"
#include "difference_hessian.hpp"

namespace columba::ipopt {

enum class MuStrategy { monotone, adaptive };
enum class HessianChoice { automatic, differences, limited_memory };

struct Settings {
  double tol = 1e-8;
  double acceptable_tol = 1e-6;
  std::int64_t acceptable_iter = 15;
  double acceptable_obj_change_tol = 1e20;
  std::int64_t max_iter = 3000;
  HessianChoice hessian = HessianChoice::automatic;
  std::int64_t limited_memory_max_history = 6;
  MuStrategy mu_strategy = MuStrategy::monotone;
  double mu_init = 0.1;
  std::string linear_solver = "mumps";
  std::int64_t print_level = 0;
  double constraint_margin = 1e-6;
};

class IpoptSolver final : public Solver {
 public:
  static OptionSet options();
  explicit IpoptSolver(const Options& options);

  std::string name() const override { return "ipopt"; }
  std::string extra_info() const override;
  Requirements requirements() const override;
  Result solve(const Problem& problem, const std::vector<Vector>& start, Context& context) override;

 private:
  bool use_constraints(const Problem& problem) const;
  // The difference Hessian the settings and the problem call for, or null for L-BFGS.
  std::unique_ptr<DifferenceHessian> difference_hessian(const Problem& problem) const;

  Settings settings_;
};

}  // namespace columba::ipopt
