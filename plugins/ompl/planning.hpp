#pragma once
// One OMPL planning problem built from a problem's path form, the plugin's one adapter:
//
// - the state space: a RealVectorStateSpace over the form's workspace box (2-D or 3-D), whose
//   motions are checked at the states OMPL's DiscreteMotionValidator interpolates every
//   longest_valid_segment_fraction of the box's largest extent (both ends included);
// - the validity checker: PathForm::valid, with its clearance (OMPL's clearance() and
//   isValid(state, dist)); the start and the goal themselves are always valid, since every path
//   the decision vector can encode begins and ends there whatever the form says of them;
// - the objective, either the path length (OMPL's PathLengthOptimizationObjective) or the
//   problem's own decomposed cost (path.hpp): motionCost(a, b) = segment_cost(a, b) +
//   vertex_cost(b) and initialCost(start) = vertex_cost(start), so that OMPL's cost of a path is
//   exactly the decomposed cost of the path through its vertices; stateCost() is vertex_cost()
//   (OMPL asks for it, these planners do not use it). The cost is not taken to be symmetric:
//   the path form does not promise it. The cost-to-go heuristic stays OMPL's default, zero, which
//   is admissible for any nonnegative cost but informs nothing: the informed planners then sample
//   the whole workspace. The cost threshold is −inf, so no solution ends a run early.
//
// Every call into the path form is charged to the meter (meter.hpp), and timed as the problem's
// work when the run times the cost; the planner runs until meter.stop().

#include <string>
#include <utility>
#include <vector>

#include "columba/path.hpp"
#include "meter.hpp"
#include "planners.hpp"

namespace columba::ompl {

enum class Objective { segments, length };

struct PlanSettings {
  Objective objective = Objective::length;
  double longest_valid_segment_fraction = 0.01;
  // OMPL's parameter names and values as setParam() takes them, applied in order.
  std::vector<std::pair<std::string, std::string>> parameters;
};

struct PlannedPath {
  enum class Kind { exact, approximate, none };
  Kind kind = Kind::none;
  std::vector<Vector> vertices;  // start, ..., goal (an approximate path is closed to the goal)
};

PlannedPath plan(const PathForm& form, const Planner& planner, const PlanSettings& settings,
                 Meter& meter);

}  // namespace columba::ompl
