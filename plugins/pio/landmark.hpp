#pragma once
// The landmark operator, shared by PIO, QPIO and AOQPIO (docs/spec.md §1.2 and §1.4.3): each step
// keeps the best N_p pigeons by current cost and moves them towards their cost-weighted centre.

#include <cstdint>

#include "columba/random.hpp"
#include "settings.hpp"
#include "swarm.hpp"

namespace columba::pio {

// N_p for the step after one with `previous` pigeons: halving (Eq. 13), or AOQPIO's geometric
// decrease or literal constant (Eq. 20).
std::int64_t landmark_population(const Settings& settings, std::int64_t previous);

// ω of iteration t (Eq. 21) under the configured clock; 1 for the halving landmark (Eq. 15).
double landmark_compression(const Settings& settings, std::int64_t t);

// Iteration t (Nc1 < t <= Nc2): keep the N_p best, then X = X + U(0,1)·ω·(Xc − X) per pigeon and
// dimension (Eq. 15, 22). Leaves the new positions unclipped and unevaluated.
void landmark_move(Swarm& swarm, const Settings& settings, std::int64_t t, Random& random);

}  // namespace columba::pio
