#include "landmark.hpp"

namespace columba::pio {

std::int64_t landmark_population(const Settings& settings, std::int64_t previous) {
  if (settings.landmark == LandmarkRule::halving) return halving_population(previous);
  if (settings.schedule == PopulationSchedule::paper)
    return paper_population(settings.population, settings.w, settings.n_dec);
  return geometric_population(previous, settings.w, settings.n_dec);
}

double landmark_compression(const Settings& settings, std::int64_t t) {
  if (settings.landmark == LandmarkRule::halving) return 1.0;
  if (settings.clock == CompressionClock::global)
    return compression_global(t, settings.nc2, settings.s);
  return compression_phase(t, settings.nc1, settings.nc2, settings.s);
}

void landmark_move(Swarm& swarm, const Settings& settings, std::int64_t t, Random& random) {
  keep_best(swarm, landmark_population(settings, swarm.size()));
  const Vector center =
      landmark_center(swarm.x, swarm.rule.fitness(swarm.cost, swarm.violation), settings.center);
  const double omega = landmark_compression(settings, t);
  // One block of D uniforms per pigeon, r in Eq. 15 / 22.
  const auto r = draw_block(swarm, 0);
  for (Eigen::Index i = 0; i < swarm.size(); ++i) {
    random.uniform(r);
    double* __restrict x = swarm.x.col(i).data();
    for (Eigen::Index d = 0; d < swarm.x.rows(); ++d)
      x[d] += r[d] * omega * (center[d] - x[d]);  // Eq. 15, 22
  }
}

}  // namespace columba::pio
