#include "pigeon_solver.hpp"

#include <utility>

#include "landmark.hpp"

namespace columba::pio {

PigeonSolver::PigeonSolver(std::string name, Variant variant, Settings settings)
    : name_(std::move(name)), variant_(variant), settings_(settings) {
  validate(settings_, name_);
}

double PigeonSolver::map_compass_factor(std::int64_t t) const {
  return settings_.adaptive_r ? adaptive_r(t, settings_.nc1, settings_.a, settings_.b)
                              : settings_.r;
}

Result PigeonSolver::solve(const Problem& problem, const std::vector<Vector>& start,
                           Context& context) {
  check_inputs(problem, name_);
  check_memory(settings_, problem);
  Swarm swarm = initial_swarm(settings_, start, context);
  prepare(swarm);
  for (std::int64_t t = 1; t <= settings_.nc2 && context.next_iteration_allowed(); ++t) {
    const bool map_compass = t <= settings_.nc1;
    if (map_compass)
      map_compass_move(swarm, t, context.random());
    else
      landmark_move(swarm, settings_, t, context.random());
    clip(swarm.x, problem.bounds());
    swarm.rule.set_iteration(t, settings_.nc2);
    evaluate(swarm, context);
    context.end_iteration(swarm.size(), map_compass ? "map-compass" : "landmark");
  }
  context.keep_candidates(swarm.best_x, swarm.best_cost);
  return context.finish(StopReason::finished);
}

}  // namespace columba::pio
