#include "search.hpp"

#include <atomic>
#include <cmath>
#include <limits>

namespace columba::lattice {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

bool within(const Node& a, const Node& b, StepBounds bounds) {
  constexpr double slack = 1e-9;  // grid values are sums of steps; allow their rounding
  return std::abs(b.lateral - a.lateral) <= bounds.lateral + slack &&
         std::abs(b.altitude - a.altitude) <= bounds.altitude + slack;
}

// Fills (best, link) for the nodes `to` from the station `from` already done. Forward, the
// segment runs from a node of `from` to one of `to`; backward, from one of `to` to one of `from`.
// Returns the number of segment costs taken, or -1 when out_of_time() stopped it.
std::int64_t relax(const PathForm& form, const std::vector<Node>& from,
                   const std::vector<double>& from_best, const std::vector<Node>& to,
                   const StepBounds* bounds, bool backward, const SearchControl& control,
                   std::vector<double>& best_out, std::vector<int>& link_out) {
  best_out.assign(to.size(), kInfinity);
  link_out.assign(to.size(), -1);
  std::vector<std::int64_t> segments(to.size(), 0);
  std::atomic<bool> stopped{false};
  auto relax_node = [&](std::size_t b) {
    if (stopped.load(std::memory_order_relaxed) || control.out_of_time()) {
      stopped.store(true, std::memory_order_relaxed);
      return;
    }
    double best = kInfinity;
    int link = -1;
    for (std::size_t a = 0; a < from.size(); ++a) {
      if (!std::isfinite(from_best[a])) continue;
      if (bounds != nullptr && !within(from[a], to[b], *bounds)) continue;
      const double segment = backward ? form.segment_cost(to[b].point, from[a].point)
                                      : form.segment_cost(from[a].point, to[b].point);
      const double candidate = from_best[a] + segment;
      ++segments[b];
      if (candidate < best) {
        best = candidate;
        link = static_cast<int>(a);
      }
    }
    if (link >= 0) {
      best_out[b] = best + form.vertex_cost(to[b].point);
      link_out[b] = link;
    }
  };
  if (control.pool != nullptr) {
    control.pool->parallel_for(to.size(), relax_node);
  } else {
    for (std::size_t b = 0; b < to.size(); ++b) relax_node(b);
  }
  if (stopped.load()) return -1;
  std::int64_t total = 0;
  for (const std::int64_t count : segments) total += count;
  return total;
}

bool any_reached(const std::vector<int>& links) {
  for (const int link : links)
    if (link >= 0) return true;
  return false;
}

}  // namespace

Stations stations_of(const std::vector<std::vector<Node>>& layers, const Node& start,
                     const Node& goal) {
  Stations stations;
  stations.reserve(layers.size() + 2);
  stations.push_back({start});
  for (const auto& layer : layers) stations.push_back(layer);
  stations.push_back({goal});
  return stations;
}

bool sweep(const PathForm& form, const Stations& stations, StepBounds bounds, bool backward,
           const SearchControl& control, Sweep& out) {
  const std::size_t count = stations.size();
  out.best.assign(count, {});
  out.link.assign(count, {});
  const std::size_t first = backward ? count - 1 : 0;
  out.best[first] = {form.vertex_cost(stations[first].front().point)};
  out.link[first] = {-1};
  for (std::size_t step = 1; step < count; ++step) {
    const std::size_t s = backward ? count - 1 - step : step;
    const std::size_t done = backward ? s + 1 : s - 1;
    std::int64_t segments = relax(form, stations[done], out.best[done], stations[s], &bounds,
                                  backward, control, out.best[s], out.link[s]);
    if (segments < 0) return false;
    if (!any_reached(out.link[s])) {
      const std::int64_t unbounded = relax(form, stations[done], out.best[done], stations[s],
                                           nullptr, backward, control, out.best[s], out.link[s]);
      if (unbounded < 0) return false;
      segments += unbounded;
    }
    if (!control.charge(segments)) return false;
  }
  return true;
}

bool find_path(const PathForm& form, const std::vector<std::vector<Node>>& layers,
               const Node& start, const Node& goal, StepBounds bounds, const SearchControl& control,
               LatticePath& path) {
  const Stations stations = stations_of(layers, start, goal);
  Sweep forward;
  if (!sweep(form, stations, bounds, false, control, forward)) return false;
  path.cost = forward.best.back().front();
  path.waypoints.assign(layers.size(), Node{});
  int node = forward.link.back().front();
  for (std::size_t s = stations.size() - 2; s >= 1; --s) {
    path.waypoints[s - 1] = stations[s][static_cast<std::size_t>(node)];
    node = forward.link[s][static_cast<std::size_t>(node)];
  }
  return true;
}

}  // namespace columba::lattice
