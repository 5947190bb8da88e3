#include "quantum.hpp"

#include <cmath>

namespace columba::pio {

// Draws per pigeon and dimension, in this order: φ ~ U(0,1), m ~ U(0,1], then (independent sign
// draw only) s = ±1. No velocity is kept: the quantum update never reads one.
void QuantumPio::map_compass_move(Swarm& swarm, std::int64_t t, Random& random) const {
  const Settings& set = settings();
  const Vector mbest = swarm.best_x.rowwise().mean();               // §1.3, Eq. 11
  const double epsilon = expansion_contraction(t, set.nc1, set.q);  // §1.3, Eq. 12
  const double decay = std::exp(-map_compass_factor(t) * static_cast<double>(t));
  for (Eigen::Index i = 0; i < swarm.size(); ++i) {
    for (Eigen::Index d = 0; d < swarm.x.rows(); ++d) {
      const double phi = random.uniform();
      const double m = random.uniform_positive();
      const double sign =
          set.sign == SignDraw::independent ? random.sign() : (phi > 0.5 ? 1.0 : -1.0);
      const double p = phi * swarm.best_x(d, i) + (1.0 - phi) * swarm.global_x[d];  // Eq. 10
      const double spread = std::abs(mbest[d] - swarm.x(d, i)) * std::log(1.0 / m);
      swarm.x(d, i) = p + sign * epsilon * spread * decay;  // Eq. 9
    }
  }
}

}  // namespace columba::pio
