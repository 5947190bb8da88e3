#include "algorithms.hpp"

namespace columba::nlopt {

namespace {

Algorithm plain(nlopt_algorithm id, const char* summary) { return {id, summary, false, {}}; }
Algorithm constrained(nlopt_algorithm id, const char* summary) { return {id, summary, true, {}}; }
Algorithm auglag(nlopt_algorithm local, const char* summary) {
  return {NLOPT_AUGLAG, summary, true, local};
}

}  // namespace

std::string Algorithm::name() const {
  if (subsidiary) return "AUGLAG+" + plain(*subsidiary, "").name();
  return nlopt_algorithm_to_string(id);
}

bool Algorithm::uses_gradient() const {
  const std::string own = subsidiary ? plain(*subsidiary, "").name() : name();
  return own.starts_with("LD_");
}

bool Algorithm::global() const { return id == NLOPT_GN_ISRES; }

const std::vector<Algorithm>& algorithms() {
  static const std::vector<Algorithm> table = {
      plain(NLOPT_LN_BOBYQA,
            "Powell's BOBYQA: bound-constrained quadratic models, derivative-free"),
      plain(NLOPT_LN_NEWUOA_BOUND, "Powell's NEWUOA quadratic models with bounds, derivative-free"),
      constrained(NLOPT_LN_COBYLA,
                  "Powell's COBYLA: linear models in a trust region, derivative-free, constrained"),
      plain(NLOPT_LN_NELDERMEAD, "Nelder-Mead simplex with bounds, derivative-free"),
      plain(NLOPT_LN_SBPLX, "Rowan's Subplex: Nelder-Mead on subspaces, derivative-free"),
      plain(NLOPT_LN_PRAXIS, "Brent's principal-axis method, derivative-free"),
      plain(NLOPT_LD_LBFGS, "limited-memory BFGS (Luksan), gradient-based"),
      plain(NLOPT_LD_VAR1,
            "limited-memory variable metric, rank-1 update (Luksan), gradient-based"),
      plain(NLOPT_LD_VAR2,
            "limited-memory variable metric, rank-2 update (Luksan), gradient-based"),
      plain(NLOPT_LD_TNEWTON, "truncated Newton (Luksan), gradient-based"),
      plain(NLOPT_LD_TNEWTON_RESTART,
            "truncated Newton with steepest-descent restarts, gradient-based"),
      plain(NLOPT_LD_TNEWTON_PRECOND, "preconditioned truncated Newton, gradient-based"),
      plain(NLOPT_LD_TNEWTON_PRECOND_RESTART,
            "preconditioned truncated Newton with restarts, gradient-based"),
      constrained(NLOPT_LD_MMA,
                  "Svanberg's method of moving asymptotes, gradient-based, constrained"),
      constrained(
          NLOPT_LD_CCSAQ,
          "Svanberg's conservative convex separable quadratic models, gradient-based, constrained"),
      constrained(
          NLOPT_LD_SLSQP,
          "Kraft's sequential least-squares quadratic programming, gradient-based, constrained"),
      constrained(NLOPT_GN_ISRES,
                  "Runarsson and Yao's improved stochastic ranking evolution strategy: global, "
                  "constrained"),
      auglag(NLOPT_LD_LBFGS, "augmented Lagrangian around L-BFGS, constrained"),
      auglag(NLOPT_LD_TNEWTON_PRECOND_RESTART,
             "augmented Lagrangian around preconditioned truncated Newton, constrained"),
      auglag(NLOPT_LN_BOBYQA, "augmented Lagrangian around BOBYQA, derivative-free, constrained"),
      auglag(NLOPT_LN_SBPLX, "augmented Lagrangian around Subplex, derivative-free, constrained"),
  };
  return table;
}

}  // namespace columba::nlopt
