#pragma once
// The local NLopt algorithms this plugin offers, one table row each.
//
// Left out on purpose: LN_NEWUOA (it ignores bounds and walks outside them; LN_NEWUOA_BOUND is
// the bounded variant), LD_LBFGS_NOCEDAL (not compiled into NLopt 2.7) and the global (G*)
// methods except ISRES, the one that handles nonlinear constraints.
//
// Constrained methods (SLSQP, MMA, CCSAQ, COBYLA, ISRES, and AUGLAG around any local method)
// receive a problem's constraints g(x) <= 0 through nlopt_add_inequality_mconstraint when the
// problem has a constrained form; the others only ever see the penalised cost. AUGLAG is offered
// as `nlopt:AUGLAG+<local>`: the augmented Lagrangian folds the constraints into a sequence of
// bound-constrained subproblems that the named local method solves.

#include <nlopt.h>

#include <optional>
#include <string>
#include <vector>

namespace columba::nlopt {

struct Algorithm {
  nlopt_algorithm id;
  const char* summary;
  bool constrained = false;  // takes nonlinear inequality constraints itself
  // For AUGLAG: the local method that solves its subproblems (id is then NLOPT_AUGLAG).
  std::optional<nlopt_algorithm> subsidiary;

  // NLopt's own spelling: "LN_BOBYQA"; "AUGLAG+LD_LBFGS" for the augmented Lagrangian.
  std::string name() const;
  // True when NLopt will ask for a gradient (the method's, or AUGLAG's local method's).
  bool uses_gradient() const;
  // A global method (ISRES): it needs no start and runs until its budget.
  bool global() const;
};

// Every algorithm the plugin offers: the local ones, ISRES and the AUGLAG combinations.
const std::vector<Algorithm>& algorithms();

}  // namespace columba::nlopt
