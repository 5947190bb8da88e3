#include "pair_screen.hpp"

#include <algorithm>

namespace columba::fleet {

std::vector<bool> pairs_within(const FleetProblem& problem, ConstVectorRef x, double reach,
                               std::vector<bool> kept) {
  const FleetForm& form = problem.form();
  const FleetModel& m = form.model();
  const auto vehicles = static_cast<std::size_t>(m.vehicle_count());
  if (kept.empty()) kept.assign(vehicles * vehicles, false);
  const Vector full = form.expand(x);
  std::vector<Trajectory> trajectories(vehicles);
  for (std::size_t k = 0; k < vehicles; ++k)
    if (form.selection().active[k])
      place(m.vehicles[k], full.data() + m.offsets[k], trajectories[k]);
  for (const VehiclePair& pair : form.pairs()) {
    if (!pair.sampled) continue;
    const std::size_t flag = static_cast<std::size_t>(pair.i) * vehicles + pair.j;
    if (!kept[flag] && closest_approach(m, trajectories, pair) < m.separation + reach)
      kept[flag] = true;
  }
  return kept;
}

int flagged(const std::vector<bool>& flags) {
  return static_cast<int>(std::count(flags.begin(), flags.end(), true));
}

}  // namespace columba::fleet
