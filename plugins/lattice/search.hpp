#pragma once
// The exact search on one lattice level: a dynamic programme over the stations, on the cost's
// own decomposition (columba/path.hpp), so the path it returns is the cheapest of every path
// that visits one node per station in order and keeps each step within the bounds:
//
//   best(start) = vertex_cost(start)
//   best(b)     = vertex_cost(b) + min over nodes a of the previous station within the step
//                 bounds of [best(a) + segment_cost(a, b)]
//
// ending at the goal. A station none of whose nodes is reachable within the step bounds is
// reached without them, so a path always exists. The nodes of a station are independent given the
// previous one and go to the thread pool as one batch; each takes the first minimum in node order,
// so the path does not depend on the thread count.
//
// The same programme run from the goal back (best_to_goal) gives, with the forward one, the
// cheapest path through every node: best(a) + best_to_goal(a) − vertex_cost(a). That is what the
// corridor search (corridors.hpp) ranks.

#include <cstdint>
#include <functional>
#include <vector>

#include "columba/path.hpp"
#include "columba/thread_pool.hpp"
#include "station_grid.hpp"

namespace columba::lattice {

struct StepBounds {
  double lateral = 0;   // largest |Δ lateral| between consecutive stations
  double altitude = 0;  // largest |Δ altitude|
};

struct LatticePath {
  std::vector<Node> waypoints;  // one per station
  double cost = 0;              // the decomposed cost: J of that path
};

// What a search is told as it goes. After each station, charge(segments) is told how many segment
// costs it took; when it returns false the search stops. out_of_time() is asked before each
// node's relaxation, so that a station of many nodes cannot outlast the run's time budget; once
// it says true the search stops the same way.
struct SearchControl {
  ThreadPool* pool = nullptr;
  std::function<bool(std::int64_t)> charge;
  std::function<bool()> out_of_time;
};

// stations[0] is the start, stations[W + 1] the goal, stations[s] the nodes of station s between.
using Stations = std::vector<std::vector<Node>>;
Stations stations_of(const std::vector<std::vector<Node>>& layers, const Node& start,
                     const Node& goal);

// One direction of the programme over all stations. Forward, best[s][b] is the cheapest cost
// from the start to node b of station s and link[s][b] its predecessor in station s − 1;
// backward, the cheapest cost from node b to the goal and its successor in station s + 1. Both
// include the vertex costs of both ends. −1 links and +inf costs mark nodes never reached.
struct Sweep {
  std::vector<std::vector<double>> best;
  std::vector<std::vector<int>> link;
};

// False when the control stopped it (sweep incomplete).
bool sweep(const PathForm& form, const Stations& stations, StepBounds bounds, bool backward,
           const SearchControl& control, Sweep& out);

// layers[s − 1] holds the nodes of station s = 1..W; start and goal are nodes too. Returns false
// (path untouched) when the control stopped the search.
bool find_path(const PathForm& form, const std::vector<std::vector<Node>>& layers,
               const Node& start, const Node& goal, StepBounds bounds, const SearchControl& control,
               LatticePath& path);

}  // namespace columba::lattice
