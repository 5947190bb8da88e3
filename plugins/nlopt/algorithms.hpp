#pragma once
// The local NLopt algorithms this plugin offers, one table row each.
//
// Left out on purpose: LN_NEWUOA (it ignores bounds and walks outside them; LN_NEWUOA_BOUND is
// the bounded variant), LD_LBFGS_NOCEDAL (not compiled into NLopt 2.7), the AUGLAG wrappers (they
// exist for nonlinear constraints, which our problems do not have) and every global (G*) method.

#include <string>
#include <vector>

#include <nlopt.h>

namespace columba::nlopt {

struct Algorithm {
  nlopt_algorithm id;
  const char* summary;

  std::string name() const;  // NLopt's own spelling: "LN_BOBYQA"
  // LD_ methods read the gradient at every call; LN_ methods never do.
  bool uses_gradient() const;
};

const std::vector<Algorithm>& local_algorithms();

}  // namespace columba::nlopt
