#pragma once
// Pair screening for the planner (docs/spec.md §5.6): a fleet's separation rows grow like
// K²·M, yet at a plan with the vehicles already near their paths only the pairs that come near
// each other can bind. A step is run on the problem with the separation rows of those pairs
// only (FleetProblem::screened); its answer is checked against every pair, and the pairs it
// brings closer than d join for another round.

#include <vector>

#include "fleet_problem.hpp"

namespace columba::fleet {

// `kept` (K·K flags, Selection::sampled; empty: none yet) with the flags of the pairs of
// `problem` (unscreened) whose closest approach over the sampled common times at x, a point of
// `problem`, is below d + reach, added. reach = 0 flags the pairs that violate the separation.
std::vector<bool> pairs_within(const FleetProblem& problem, ConstVectorRef x, double reach,
                               std::vector<bool> kept);

// How many of the flags are set.
int flagged(const std::vector<bool>& flags);

}  // namespace columba::fleet
