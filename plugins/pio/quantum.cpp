#include "quantum.hpp"

#include <cmath>

#include "columba/vector_math.hpp"

namespace columba::pio {

namespace {

// Eq. 9-10 for one pigeon: x = p ± ε·|mbest − x|·ln(1/m)·decay, p = φ·Xp + (1 − φ)·Xg. The sign
// is drawn (independent) or taken from φ; the choice is a template argument, so the loop has no
// branch and vectorises, columba's log included.
template <bool kIndependentSign>
COLUMBA_VECTOR_CLONES void quantum_step(
    Eigen::Index dimension, double* __restrict x, const double* __restrict best,
    const double* __restrict global, const double* __restrict mbest, const double* __restrict phi,
    const double* __restrict m, const double* __restrict sign_draw, double epsilon, double decay) {
  for (Eigen::Index d = 0; d < dimension; ++d) {
    const double sign = kIndependentSign ? sign_draw[d] : (phi[d] > 0.5 ? 1.0 : -1.0);
    const double p = phi[d] * best[d] + (1.0 - phi[d]) * global[d];               // Eq. 10
    const double spread = std::abs(mbest[d] - x[d]) * -math::log_positive(m[d]);  // ln(1/m)
    x[d] = p + sign * epsilon * spread * decay;                                   // Eq. 9
  }
}

}  // namespace

// Draws per pigeon, in blocks of D: φ ~ U(0,1) (with the independent sign draw, each sign from a
// spare bit of its φ's word), then m ~ U(0,1]. No velocity is kept: the quantum update never
// reads one.
void QuantumPio::map_compass_move(Swarm& swarm, std::int64_t t, Random& random) const {
  const Settings& set = settings();
  swarm.mean_best = swarm.best_x.rowwise().mean();                  // §1.3, Eq. 11
  const double epsilon = expansion_contraction(t, set.nc1, set.q);  // §1.3, Eq. 12
  const double decay = std::exp(-map_compass_factor(t) * static_cast<double>(t));
  const bool independent = set.sign == SignDraw::independent;
  const auto phi = draw_block(swarm, 0), m = draw_block(swarm, 1), sign = draw_block(swarm, 2);
  const Eigen::Index dimension = swarm.x.rows();
  for (Eigen::Index i = 0; i < swarm.size(); ++i) {
    if (independent) {
      random.uniform_with_signs(phi, sign);
    } else {
      random.uniform(phi);
    }
    random.uniform_positive(m);
    const auto step = independent ? quantum_step<true> : quantum_step<false>;
    step(dimension, swarm.x.col(i).data(), swarm.best_x.col(i).data(), swarm.global_x.data(),
         swarm.mean_best.data(), phi.data(), m.data(), sign.data(), epsilon, decay);
  }
}

}  // namespace columba::pio
