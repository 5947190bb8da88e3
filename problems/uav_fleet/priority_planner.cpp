#include "priority_planner.hpp"

#include <algorithm>
#include <numeric>
#include <sstream>

#include "columba/error.hpp"
#include "columba/json_text.hpp"
#include "columba/pipeline_spec.hpp"
#include "columba/registry.hpp"
#include "columba/run.hpp"
#include "fleet_problem.hpp"
#include "trajectory.hpp"

namespace columba::fleet {

namespace {

// The fleet evaluations kept for the trace rows (after timing, priority and polish).
constexpr std::int64_t kTraceEvaluations = 3;

// An option's pipeline: the text form ("lattice -> nlopt:LD_SLSQP") or, when it opens with '[' or
// '{', the JSON form, whose stages may carry options (columba/pipeline_spec.hpp).
PipelineSpec pipeline_of(const std::string& option, const std::string& text) {
  const std::string where = "solver 'fleet:priority': option '" + option + "'";
  const auto first = text.find_first_not_of(" \t\n");
  if (first == std::string::npos || (text[first] != '[' && text[first] != '{'))
    return parse_pipeline(text);
  return pipeline_from_json(parse_json(text, where), where);
}

// Runs the steps' pipelines on sub-problems, each with an equal share of what the run has left.
class Steps {
 public:
  Steps(Context& context, int steps) : context_(context), steps_left_(steps) {}

  // The best point of `pipeline` run on `problem` from `start` (empty: a cold start), or start
  // when no stage improved on it.
  Vector run(const std::string& option, const std::string& pipeline, const Problem& problem,
             Vector start);

 private:
  Budget share();

  Registry registry_;
  Context& context_;
  int steps_left_;
};

Budget Steps::share() {
  const Evaluator& e = context_.evaluator();
  const int steps = std::max(steps_left_--, 1);
  Budget b;
  if (context_.budget().evaluations)
    b.evaluations = std::max<std::int64_t>((e.remaining() - kTraceEvaluations) / steps, 0);
  if (context_.budget().seconds)
    b.seconds = std::max(*context_.budget().seconds - e.elapsed_seconds(), 0.0) / steps;
  return b;
}

Vector Steps::run(const std::string& option, const std::string& pipeline, const Problem& problem,
                  Vector start) {
  const Budget budget = share();
  if (pipeline.empty()) return start;
  const PipelineSpec spec = pipeline_of(option, pipeline);
  double best_cost = std::numeric_limits<double>::infinity();
  std::int64_t used = 0;
  if (start.size() > 0) {
    best_cost = problem.evaluate(start);
    used += context_.evaluator().charge(1) ? 1 : 0;
  }
  for (const StageSpec& stage : spec.stages) {
    Budget left = budget;
    if (left.evaluations) left.evaluations = *left.evaluations - used;
    if ((left.evaluations && *left.evaluations <= 0) || context_.evaluator().exhausted()) break;
    const std::shared_ptr<Solver> solver = registry_.make_solver(stage.solver, stage.options);
    RunSettings settings;
    settings.seed = context_.random().bits();
    settings.pool = context_.evaluator().pool();
    settings.budget = stage.budget.tightened_by(left);
    std::vector<Vector> from;
    if (start.size() > 0) from.push_back(start);
    const Result r = run_solver(problem, *solver, from, settings);
    context_.evaluator().charge(r.evaluations);
    used += r.evaluations;
    if (r.best_x.size() > 0 && r.best_cost <= best_cost) {
      start = r.best_x;
      best_cost = r.best_cost;
    }
  }
  return start;
}

const FleetProblem& fleet_of(const Problem& problem) {
  const auto* fleet = dynamic_cast<const FleetProblem*>(&problem);
  if (fleet == nullptr || fleet->form().free_vehicles().size() != fleet->model()->vehicles.size())
    throw usage_error(
        "solver 'fleet:priority' plans the problem 'uav_fleet' (every vehicle free); "
        "got '" +
        problem.name() + "'");
  return *fleet;
}

std::vector<Trajectory> trajectories_of(const FleetModel& m, const Vector& x) {
  std::vector<Trajectory> t(m.vehicles.size());
  for (std::size_t k = 0; k < t.size(); ++k) place(m.vehicles[k], x.data() + m.offsets[k], t[k]);
  return t;
}

// Step 2: one arrival time for all (priority_planner.hpp), each speed within its range.
void time_arrivals(const FleetModel& m, Vector& x) {
  if (!m.simultaneous) return;
  const std::vector<Trajectory> t = trajectories_of(m, x);
  double earliest = 0, latest = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < t.size(); ++k) {
    earliest = std::max(earliest, t[k].length / m.scenario.vehicles[k].speed.max);
    latest = std::min(latest, t[k].length / m.scenario.vehicles[k].speed.min);
  }
  const double arrival = (earliest + latest) / 2;
  for (std::size_t k = 0; k < t.size(); ++k) {
    const SpeedRange& range = m.scenario.vehicles[k].speed;
    x[m.offsets[k] + m.speed_index(static_cast<int>(k))] =
        std::clamp(t[k].length / arrival, range.min, range.max);
  }
}

std::vector<int> priority_order(const FleetModel& m, const Vector& x, bool longest_first) {
  std::vector<int> order(m.vehicles.size());
  std::iota(order.begin(), order.end(), 0);
  if (!longest_first) return order;
  const std::vector<Trajectory> t = trajectories_of(m, x);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return t[static_cast<std::size_t>(a)].length > t[static_cast<std::size_t>(b)].length;
  });
  return order;
}

void set_block(const FleetModel& m, int k, const Vector& block, Vector& x) {
  x.segment(m.offsets[static_cast<std::size_t>(k)], m.block_size(k)) = block;
}

Vector block_of(const FleetModel& m, int k, const Vector& x) {
  return x.segment(m.offsets[static_cast<std::size_t>(k)], m.block_size(k));
}

void record(Context& context, const Vector& x, const char* phase) {
  context.evaluator().evaluate(x);
  context.end_iteration(1, phase);
}

}  // namespace

OptionSet PriorityPlanner::options() {
  return OptionSet()
      .text("alone", "lattice -> nlopt:LD_SLSQP",
            "pipeline planning each vehicle by itself (text, or JSON with stage options)")
      .text("against", "nlopt:LD_SLSQP",
            "pipeline replanning a vehicle against the vehicles before it; empty: none")
      .text("polish", "nlopt:LD_SLSQP", "pipeline polishing every vehicle together; empty: none")
      .choice("order", "index", {"index", "longest_first"},
              "priority order: the scenario's, or the longest path alone first");
}

PriorityPlanner::PriorityPlanner(const Options& o)
    : alone_(o.text("alone")),
      against_(o.text("against")),
      polish_(o.text("polish")),
      longest_first_(o.text("order") == "longest_first") {
  if (alone_.empty())
    throw usage_error("solver 'fleet:priority': option 'alone' must name a pipeline");
  pipeline_of("alone", alone_);
  if (!against_.empty()) pipeline_of("against", against_);
  if (!polish_.empty()) pipeline_of("polish", polish_);
}

std::string PriorityPlanner::extra_info() const {
  std::ostringstream out;
  out << "alone: " << alone_ << "; against: " << (against_.empty() ? "-" : against_)
      << "; polish: " << (polish_.empty() ? "-" : polish_)
      << "; order: " << (longest_first_ ? "longest_first" : "index");
  return out.str();
}

Result PriorityPlanner::solve(const Problem& problem, const std::vector<Vector>& start,
                              Context& context) {
  const FleetProblem& fleet = fleet_of(problem);
  const FleetModel& m = *fleet.model();
  const int vehicles = m.vehicle_count();
  Vector x = start.empty() ? fleet.form().fixed() : problem.bounds().clamp(start.front());
  Steps steps(context, 2 * vehicles);
  for (int k = 0; k < vehicles; ++k) {
    const auto alone = fleet.part(k, x, {});
    const Vector planned = steps.run("alone", alone_, *alone, Vector());
    if (planned.size() > 0) set_block(m, k, planned, x);
  }
  time_arrivals(m, x);
  record(context, x, "alone");
  const std::vector<int> order = priority_order(m, x, longest_first_);
  for (int r = 1; r < vehicles; ++r) {
    const int k = order[static_cast<std::size_t>(r)];
    const auto against = fleet.part(k, x, std::vector<int>(order.begin(), order.begin() + r));
    set_block(m, k, steps.run("against", against_, *against, block_of(m, k, x)), x);
  }
  record(context, x, "priority");
  x = steps.run("polish", polish_, fleet, x);
  record(context, x, "polish");
  return context.finish(StopReason::finished);
}

}  // namespace columba::fleet
