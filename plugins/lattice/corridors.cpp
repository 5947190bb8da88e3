#include "corridors.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <tuple>

namespace columba::lattice {

namespace {

struct Candidate {
  double cost = 0;
  std::size_t station = 0;
  std::size_t node = 0;
};

// The cheapest path through each (station, component, cell of the spread), cheapest first.
std::vector<Candidate> candidates(const PathForm& form, const Stations& stations,
                                  const Sweep& forward, const Sweep& backward,
                                  const Passages& passages, Spread spread) {
  std::vector<Candidate> out;
  for (std::size_t s = 1; s + 1 < stations.size(); ++s) {
    std::map<std::tuple<int, long, long>, Candidate> best;
    for (std::size_t b = 0; b < stations[s].size(); ++b) {
      const Node& node = stations[s][b];
      const double through =
          forward.best[s][b] + backward.best[s][b] - form.vertex_cost(node.point);
      if (!std::isfinite(through)) continue;
      const auto key = std::make_tuple(passages.component(static_cast<int>(s), node),
                                       std::lround(std::floor(node.lateral / spread.lateral)),
                                       std::lround(std::floor(node.altitude / spread.altitude)));
      const auto found = best.find(key);
      if (found == best.end() || through < found->second.cost) best[key] = {through, s, b};
    }
    for (const auto& entry : best) out.push_back(entry.second);
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const Candidate& a, const Candidate& b) { return a.cost < b.cost; });
  return out;
}

LatticePath path_through(const Stations& stations, const Sweep& forward, const Sweep& backward,
                         const Candidate& c) {
  LatticePath path;
  path.cost = c.cost;
  path.waypoints.assign(stations.size() - 2, Node{});
  int node = static_cast<int>(c.node);
  for (std::size_t s = c.station; s >= 1 && node >= 0; --s) {
    path.waypoints[s - 1] = stations[s][static_cast<std::size_t>(node)];
    node = forward.link[s][static_cast<std::size_t>(node)];
  }
  node = backward.link[c.station][c.node];
  for (std::size_t s = c.station + 1; s + 1 < stations.size() && node >= 0; ++s) {
    path.waypoints[s - 1] = stations[s][static_cast<std::size_t>(node)];
    node = backward.link[s][static_cast<std::size_t>(node)];
  }
  return path;
}

}  // namespace

bool distinct_topology(const CorridorPath& a, const CorridorPath& b) {
  for (std::size_t i = 0; i < a.signature.size() && i < b.signature.size(); ++i)
    if (a.signature[i] >= 0 && b.signature[i] >= 0 && a.signature[i] != b.signature[i]) return true;
  return false;
}

bool distinct_corridors(const CorridorPath& a, const CorridorPath& b, Spread spread) {
  if (distinct_topology(a, b)) return true;
  // Apart by half the spread on average over the stations: two paths that part at one station
  // only (a kink, a node either side of a crest) fall into one basin of a refiner.
  const std::size_t count = std::min(a.path.waypoints.size(), b.path.waypoints.size());
  double apart = 0;
  for (std::size_t s = 0; s < count; ++s) {
    const Node& p = a.path.waypoints[s];
    const Node& q = b.path.waypoints[s];
    apart += std::max(std::abs(p.lateral - q.lateral) / spread.lateral,
                      std::abs(p.altitude - q.altitude) / spread.altitude);
  }
  return count > 0 && apart >= 0.5 * static_cast<double>(count);
}

std::vector<CorridorPath> best_corridors(const PathForm& form,
                                         const std::vector<std::vector<Node>>& layers,
                                         const Node& start, const Node& goal, StepBounds bounds,
                                         const SearchControl& control, const Passages& passages,
                                         Spread spread, int count) {
  const Stations stations = stations_of(layers, start, goal);
  Sweep forward, backward;
  if (!sweep(form, stations, bounds, false, control, forward) ||
      !sweep(form, stations, bounds, true, control, backward))
    return {};
  std::vector<CorridorPath> paths;
  for (const Candidate& c : candidates(form, stations, forward, backward, passages, spread)) {
    paths.push_back({path_through(stations, forward, backward, c), {}});
    paths.back().signature = passages.signature(paths.back().path, start, goal);
  }
  // Corridors of another topology first (another side of an obstacle, another gap), then, while
  // room is left, other valleys of the same one.
  std::vector<CorridorPath> kept;
  std::vector<bool> taken(paths.size(), false);
  for (const bool topology_only : {true, false}) {
    for (std::size_t i = 0; i < paths.size() && static_cast<int>(kept.size()) < count; ++i) {
      const auto apart = [&](const CorridorPath& other) {
        return topology_only ? distinct_topology(paths[i], other)
                             : distinct_corridors(paths[i], other, spread);
      };
      if (!taken[i] && std::all_of(kept.begin(), kept.end(), apart)) {
        kept.push_back(paths[i]);
        taken[i] = true;
      }
    }
  }
  std::stable_sort(kept.begin(), kept.end(), [](const CorridorPath& a, const CorridorPath& b) {
    return a.path.cost < b.path.cost;
  });
  return kept;
}

}  // namespace columba::lattice
