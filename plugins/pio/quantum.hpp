#pragma once
// The quantum-behaved map and compass shared by QPIO and AOQPIO (docs/spec.md §1.3, Eq. 9-12).

#include "pigeon_solver.hpp"

namespace columba::pio {

class QuantumPio : public PigeonSolver {
 protected:
  using PigeonSolver::PigeonSolver;

 private:
  void map_compass_move(Swarm& swarm, std::int64_t t, Random& random) const override;
};

}  // namespace columba::pio
