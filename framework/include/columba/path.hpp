#pragma once
// The path form: an optional capability of a problem whose decision vector encodes a path from a
// fixed start to a fixed goal through a fixed number of waypoints. Planners (the lattice, OMPL's
// planners) search the workspace instead of the decision space; they hand their path back
// through waypoints_to_decision(), and the problem scores the decision vector, so every table
// compares like with like.
//
// Points are in the workspace's coordinates (uav_path: world x east, y north, z up, in km;
// spso_uav: column, row and height above ground). A workspace is 2-D or 3-D (the size of its
// bounds and of start and goal); the lattice and OMPL's planners plan in either. In a 3-D
// workspace the last coordinate is the altitude: planners that build a grid take its levels as
// absolute values and lay their stations and lateral offsets in the horizontal plane; in 2-D they
// have no vertical axis (the lattice's vertical options are then unused).
//
// The decomposition (optional) is what lets a planner score partial paths exactly: for a path
// P_0 = start, P_1..P_W, P_{W+1} = goal whose waypoints are in the problem's order (uav_path:
// increasing along-track distance),
//
//   evaluate(waypoints_to_decision(P_1..P_W)) = Σ_{j=0}^{W+1} vertex_cost(P_j)
//                                             + Σ_{i=1}^{W+1} segment_cost(P_{i−1}, P_i)
//
// A cost with a term that spans more than one segment (a turn angle, as spso_uav's J4) does not
// decompose; such a problem says decomposes() = false: OMPL's planners then minimise the path
// length, and the lattice, which needs the decomposition, refuses the problem.
//
// What the planners make of it. The lattice builds paths of exactly W waypoints, so it minimises
// the problem's cost itself, whatever the terms. OMPL's planners build paths with as many
// vertices as their trees give and minimise Σ segment_cost + Σ vertex_cost over those vertices;
// the plugin then resamples the path to W waypoints at equal arc length (j·L/(W + 1), j = 1..W,
// start and goal kept) and the problem scores that. OMPL's cost is the problem's only when
// segment_cost is additive over a split (segment_cost(a, c) = segment_cost(a, b) +
// segment_cost(b, c) for b on the segment: a length, an integral along it) and vertex_cost is
// zero. A squared length is not: splitting a segment halves its term, so the planner's own cost
// favours many short segments and is a guide, not the problem's cost. Resampling also puts chords
// between the new waypoints that may cut a corner of the planner's path, and a decision vector
// that orders its waypoints (uav_path: along the track) reorders a path that doubles back, so a
// valid plan can come back slightly infeasible: follow the planner with a local refiner
// (`ompl:BITstar -> nlopt:LD_SLSQP`), or give valid() a margin, or use more waypoints.

#include <vector>

#include "columba/export.hpp"
#include "columba/problem.hpp"
#include "columba/types.hpp"

namespace columba {

class COLUMBA_EXPORT PathForm {
 public:
  virtual ~PathForm();

  // W: the waypoints between start and goal that the decision vector holds.
  virtual int waypoint_count() const = 0;
  virtual Vector start() const = 0;
  virtual Vector goal() const = 0;
  // An axis-aligned box holding every point a waypoint may take (it may hold more: valid() says).
  virtual const Bounds& workspace() const = 0;

  // True when a waypoint may stand at p: inside the region the decision vector can encode and
  // clear of every obstacle. When clearance is not null it receives the margin by which p clears
  // the nearest obstacle (negative inside one), or +inf where the problem cannot say. Thread-safe.
  virtual bool valid(ConstVectorRef p, double* clearance = nullptr) const = 0;

  // The path a decision vector encodes, waypoints only (start and goal excluded), in the order
  // the path visits them; and back. waypoints_to_decision(decision_to_waypoints(x)) has the same
  // cost as x.
  virtual std::vector<Vector> decision_to_waypoints(ConstVectorRef x) const = 0;
  virtual Vector waypoints_to_decision(const std::vector<Vector>& waypoints) const = 0;

  // --- Decomposition (optional): the cost as a sum of vertex and segment terms, see above ---
  virtual bool decomposes() const { return false; }
  // Called only when decomposes(); thread-safe; the defaults throw.
  virtual double vertex_cost(ConstVectorRef p) const;
  virtual double segment_cost(ConstVectorRef a, ConstVectorRef b) const;
};

}  // namespace columba
