#include "algorithms.hpp"

namespace columba::nlopt {

std::string Algorithm::name() const { return nlopt_algorithm_to_string(id); }

bool Algorithm::uses_gradient() const { return name().starts_with("LD_"); }

const std::vector<Algorithm>& local_algorithms() {
  static const std::vector<Algorithm> table = {
      {NLOPT_LN_BOBYQA, "Powell's BOBYQA: bound-constrained quadratic models, derivative-free"},
      {NLOPT_LN_NEWUOA_BOUND, "Powell's NEWUOA quadratic models with bounds, derivative-free"},
      {NLOPT_LN_COBYLA, "Powell's COBYLA: linear models in a trust region, derivative-free"},
      {NLOPT_LN_NELDERMEAD, "Nelder-Mead simplex with bounds, derivative-free"},
      {NLOPT_LN_SBPLX, "Rowan's Subplex: Nelder-Mead on subspaces, derivative-free"},
      {NLOPT_LN_PRAXIS, "Brent's principal-axis method, derivative-free"},
      {NLOPT_LD_LBFGS, "limited-memory BFGS (Luksan), gradient-based"},
      {NLOPT_LD_VAR1, "limited-memory variable metric, rank-1 update (Luksan), gradient-based"},
      {NLOPT_LD_VAR2, "limited-memory variable metric, rank-2 update (Luksan), gradient-based"},
      {NLOPT_LD_TNEWTON, "truncated Newton (Luksan), gradient-based"},
      {NLOPT_LD_TNEWTON_RESTART, "truncated Newton with steepest-descent restarts, gradient-based"},
      {NLOPT_LD_TNEWTON_PRECOND, "preconditioned truncated Newton, gradient-based"},
      {NLOPT_LD_TNEWTON_PRECOND_RESTART,
       "preconditioned truncated Newton with restarts, gradient-based"},
      {NLOPT_LD_MMA, "Svanberg's method of moving asymptotes, gradient-based"},
      {NLOPT_LD_CCSAQ, "Svanberg's conservative convex separable quadratic models, gradient-based"},
      {NLOPT_LD_SLSQP, "Kraft's sequential least-squares quadratic programming, gradient-based"},
  };
  return table;
}

}  // namespace columba::nlopt
