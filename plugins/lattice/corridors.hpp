#pragma once
// The cheapest paths of one lattice level in distinct corridors: not the k best paths, which
// differ by a node here and there, but the best path of each of the k cheapest corridors. Two
// paths lie in distinct corridors when they cross some scan line in different free components
// (passages.hpp: opposite sides of an obstacle, different gaps of a wall), or when they lie far
// apart — on average over the stations, half a `spread` apart laterally or in altitude — which
// tells apart the valleys of one open space, where a local refiner would not cross from one to
// the other.
//
// A forward and a backward sweep (search.hpp) give the cheapest path through every node. The
// cheapest path through each component of each station, and through each cell of `spread` of
// it, is a candidate. Candidates are taken in order of cost, first those of another topology
// than every one kept (crossing some line in another component), then, while fewer than `count`
// are kept, those far from every one kept. The first kept is the level's cheapest path; the
// cheapest path of another topology is kept too (it passes some station in another component,
// and it is the cheapest path through that one); others may miss a corridor that every cheaper
// path through its cells shadows.

#include <vector>

#include "passages.hpp"
#include "search.hpp"

namespace columba::lattice {

struct Spread {
  double lateral = 0;
  double altitude = 0;
};

// A path with what tells its corridor: the components it crosses (Passages::signature).
struct CorridorPath {
  LatticePath path;
  std::vector<int> signature;
};

// True when two paths cross some scan line in different components.
bool distinct_topology(const CorridorPath& a, const CorridorPath& b);
// True when two paths lie in distinct corridors, as above.
bool distinct_corridors(const CorridorPath& a, const CorridorPath& b, Spread spread);

// At most `count` paths, cheapest first; empty when the control stopped the search.
std::vector<CorridorPath> best_corridors(const PathForm& form,
                                         const std::vector<std::vector<Node>>& layers,
                                         const Node& start, const Node& goal, StepBounds bounds,
                                         const SearchControl& control, const Passages& passages,
                                         Spread spread, int count);

}  // namespace columba::lattice
