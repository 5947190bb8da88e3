#include "search.hpp"

#include <atomic>
#include <cmath>
#include <limits>

namespace columba::lattice {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct Layer {
  std::vector<double> best;  // best(node)
  std::vector<int> parent;   // index in the previous layer, −1 for none
};

bool within(const Node& a, const Node& b, StepBounds bounds) {
  constexpr double slack = 1e-9;  // grid values are sums of steps; allow their rounding
  return std::abs(b.lateral - a.lateral) <= bounds.lateral + slack &&
         std::abs(b.altitude - a.altitude) <= bounds.altitude + slack;
}

// Fills `next` for the nodes `to`, from the layer `from` over the nodes `previous`. Returns the
// number of segment costs taken, or -1 when out_of_time() stopped it.
std::int64_t relax(const PathForm& form, const std::vector<Node>& previous, const Layer& from,
                   const std::vector<Node>& to, const StepBounds* bounds, ThreadPool* pool,
                   const std::function<bool()>& out_of_time, Layer& next) {
  next.best.assign(to.size(), kInfinity);
  next.parent.assign(to.size(), -1);
  std::vector<std::int64_t> segments(to.size(), 0);
  std::atomic<bool> stopped{false};
  auto relax_node = [&](std::size_t b) {
    if (stopped.load(std::memory_order_relaxed) || out_of_time()) {
      stopped.store(true, std::memory_order_relaxed);
      return;
    }
    double best = kInfinity;
    int parent = -1;
    for (std::size_t a = 0; a < previous.size(); ++a) {
      if (!std::isfinite(from.best[a])) continue;
      if (bounds != nullptr && !within(previous[a], to[b], *bounds)) continue;
      const double candidate = from.best[a] + form.segment_cost(previous[a].point, to[b].point);
      ++segments[b];
      if (candidate < best) {
        best = candidate;
        parent = static_cast<int>(a);
      }
    }
    if (parent >= 0) {
      next.best[b] = best + form.vertex_cost(to[b].point);
      next.parent[b] = parent;
    }
  };
  if (pool != nullptr) {
    pool->parallel_for(to.size(), relax_node);
  } else {
    for (std::size_t b = 0; b < to.size(); ++b) relax_node(b);
  }
  if (stopped.load()) return -1;
  std::int64_t total = 0;
  for (const std::int64_t count : segments) total += count;
  return total;
}

bool any_reached(const Layer& layer) {
  for (const int parent : layer.parent)
    if (parent >= 0) return true;
  return false;
}

}  // namespace

bool find_path(const PathForm& form, const std::vector<std::vector<Node>>& layers,
               const Node& start, const Node& goal, StepBounds bounds, ThreadPool* pool,
               const std::function<bool(std::int64_t)>& charge,
               const std::function<bool()>& out_of_time, LatticePath& path) {
  std::vector<std::vector<Node>> stations;
  stations.reserve(layers.size() + 2);
  stations.push_back({start});
  for (const auto& layer : layers) stations.push_back(layer);
  stations.push_back({goal});

  std::vector<Layer> dp(stations.size());
  dp[0].best = {form.vertex_cost(start.point)};
  dp[0].parent = {-1};
  for (std::size_t s = 1; s < stations.size(); ++s) {
    std::int64_t segments =
        relax(form, stations[s - 1], dp[s - 1], stations[s], &bounds, pool, out_of_time, dp[s]);
    if (segments < 0) return false;
    if (!any_reached(dp[s])) {
      const std::int64_t unbounded =
          relax(form, stations[s - 1], dp[s - 1], stations[s], nullptr, pool, out_of_time, dp[s]);
      if (unbounded < 0) return false;
      segments += unbounded;
    }
    if (!charge(segments)) return false;
  }

  path.cost = dp.back().best.front();
  path.waypoints.assign(layers.size(), Node{});
  int node = dp.back().parent.front();
  for (std::size_t s = stations.size() - 2; s >= 1; --s) {
    path.waypoints[s - 1] = stations[s][static_cast<std::size_t>(node)];
    node = dp[s].parent[static_cast<std::size_t>(node)];
  }
  return true;
}

}  // namespace columba::lattice
