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

// layers[s − 1] holds the nodes of station s = 1..W; start and goal are nodes too. After each
// station, charge(segments) is told how many segment costs it took; when it returns false the
// search stops and find_path returns false (path untouched). out_of_time() is asked before each
// node's relaxation, so that a station of many nodes cannot outlast the run's time budget; once
// it says true the search stops the same way.
bool find_path(const PathForm& form, const std::vector<std::vector<Node>>& layers,
               const Node& start, const Node& goal, StepBounds bounds, ThreadPool* pool,
               const std::function<bool(std::int64_t)>& charge,
               const std::function<bool()>& out_of_time, LatticePath& path);

}  // namespace columba::lattice
