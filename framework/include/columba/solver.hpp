#pragma once
// The Solver contract: one interface for global swarms and local refiners.
//
// solve() receives the problem, the start (empty for a global solver's cold start; the previous
// pipeline stage's best point otherwise) and the run's context. A local method requires a start;
// a global one seeds its population with it. What a solver needs from the problem is declared in
// requirements() so that a pipeline is refused before it runs, with a message saying what is
// missing.

#include <string>
#include <vector>

#include "columba/context.hpp"
#include "columba/export.hpp"
#include "columba/problem.hpp"
#include "columba/result.hpp"

namespace columba {

struct Requirements {
  bool gradient = false;       // Problem::has_gradient()
  bool least_squares = false;  // Problem::has_least_squares()
  bool start = false;          // a start point (local methods)
  // After the first three, so that plugins' positional initialisers keep their meaning.
  bool constraints = false;             // Problem::has_constraints()
  bool constraint_derivatives = false;  // Problem::has_constraint_derivatives()
  bool path = false;                    // Problem::path_form() not null
  bool path_decomposition = false;      // ... and its cost decomposes into segment terms
};

class COLUMBA_EXPORT Solver {
 public:
  virtual ~Solver();

  virtual std::string name() const = 0;
  // A human summary of the settings ("N = 150, Nc1 = 150, Nc2 = 200"); pagmo's get_extra_info().
  virtual std::string extra_info() const { return name(); }
  virtual Requirements requirements() const { return {}; }

  virtual Result solve(const Problem& problem, const std::vector<Vector>& start,
                       Context& context) = 0;
};

// Throws a usage error naming the solver, the problem and what is missing when the problem does
// not offer what the solver needs (or a start is required and none is given).
void check_requirements(const Solver& solver, const Problem& problem, bool has_start);

}  // namespace columba
