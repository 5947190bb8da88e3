#include "fleet_report.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "report.hpp"

namespace columba::fleet {

namespace {

struct PairMetrics {
  double min_separation = std::numeric_limits<double>::infinity();
  double separation_violation = 0, arrival_violation = 0;
};

PairMetrics pair_metrics(const FleetForm& form, const std::vector<Trajectory>& trajectories) {
  const FleetModel& m = form.model();
  PairMetrics metrics;
  PairScratch scratch;
  for (const VehiclePair& pair : form.pairs())
    for (int r = first_row(m, pair); r < m.pair_rows(); ++r) {
      const double row = pair_row(m, trajectories, pair, r, 0.0, nullptr, nullptr, scratch);
      if (r < m.time_samples) {
        metrics.min_separation = std::min(metrics.min_separation, m.separation - row);
        metrics.separation_violation += std::max(row, 0.0);
      } else {
        metrics.arrival_violation += std::max(row, 0.0);
      }
    }
  return metrics;
}

}  // namespace

nlohmann::json fleet_report(const FleetForm& form, ConstVectorRef x) {
  const FleetModel& m = form.model();
  const Vector full = form.expand(x);
  std::vector<Trajectory> trajectories(static_cast<std::size_t>(m.vehicle_count()));
  nlohmann::json vehicles = nlohmann::json::array();
  double path_length = 0, first = INFINITY, last = -INFINITY;
  bool feasible = true;
  for (int k = 0; k < m.vehicle_count(); ++k) {
    if (!form.selection().active[static_cast<std::size_t>(k)]) continue;
    const uav::Model& vk = m.vehicles[static_cast<std::size_t>(k)];
    const double* block = full.data() + m.offsets[static_cast<std::size_t>(k)];
    Trajectory& t = trajectories[static_cast<std::size_t>(k)];
    place(vk, block, t);
    nlohmann::json v = uav::report(vk, block);
    v["name"] = m.scenario.vehicles[static_cast<std::size_t>(k)].name;
    v["speed"] = t.speed;
    v["arrival_time"] = t.arrival;
    path_length += v["path_length"].get<double>();
    feasible = feasible && v["feasible"].get<bool>();
    first = std::min(first, t.arrival);
    last = std::max(last, t.arrival);
    vehicles.push_back(std::move(v));
  }
  const PairMetrics pairs = pair_metrics(form, trajectories);
  nlohmann::json report = {
      {"vehicles", std::move(vehicles)},
      {"cost", form.cost(x)},
      {"path_length", path_length},
      {"separation", m.separation},
      {"arrival_spread", last - first},
      {"separation_violation", pairs.separation_violation},
      {"arrival_violation", pairs.arrival_violation},
      {"feasible", feasible && pairs.separation_violation == 0 && pairs.arrival_violation == 0},
  };
  report["min_separation"] =
      form.pairs().empty() ? nlohmann::json(nullptr) : nlohmann::json(pairs.min_separation);
  return report;
}

}  // namespace columba::fleet
