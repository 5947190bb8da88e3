#include "priority_planner.hpp"

#include <algorithm>
#include <numeric>
#include <optional>
#include <sstream>

#include "columba/error.hpp"
#include "columba/json_text.hpp"
#include "columba/pipeline.hpp"
#include "columba/registry.hpp"
#include "columba/run.hpp"
#include "fleet_problem.hpp"
#include "pair_screen.hpp"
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

// polish_scope = auto polishes the fleet jointly up to this many decision variables (4 vehicles
// of W = 20), and each vehicle against the others beyond: SLSQP's step solves a dense
// least-squares problem in all D = Σ_k (3W_k + 1) variables, O(D³) per iteration, and on 8
// crossing vehicles of W = 20 a joint polish took minutes where one per vehicle took seconds
// (docs/results/fleet.md), while K polishes of one vehicle grow with K.
constexpr int kJointPolishLimit = 250;

// The rounds of a screened step (pair_screen.hpp): the first, and the repairs when its answer
// brings pairs it did not see closer than d.
constexpr int kScreenRounds = 3;

// Runs the steps' pipelines on sub-problems, each with an equal share of what the run has left.
class Steps {
 public:
  Steps(Context& context, int steps) : context_(context), steps_left_(steps) {}

  // The best point of `pipeline` run on `problem` from `start` (empty: a cold start), or start
  // when no stage improved on it.
  Vector run(const std::string& option, const std::string& pipeline, const Problem& problem,
             Vector start);
  // The same from `start` on the fleet problem `problem` screened to the pairs within d + reach
  // of each other (reach unset: unscreened), with up to kScreenRounds − 1 repairs; the answer
  // is kept when it costs no more than start on the whole `problem`.
  Vector run_screened(const std::string& option, const std::string& pipeline,
                      const FleetProblem& problem, Vector start, std::optional<double> reach);

 private:
  Budget share();
  // run() within `budget` (seconds counted from the step's share()); adds the evaluations
  // spent to `used`.
  Vector run_within(const Budget& budget, const PipelineSpec& spec, const Problem& problem,
                    Vector start, std::int64_t& used);

  Registry registry_;
  Context& context_;
  int steps_left_;
  double started_ = 0;  // the evaluator's elapsed seconds at the last share()
};

Budget Steps::share() {
  const Evaluator& e = context_.evaluator();
  const int steps = std::max(steps_left_--, 1);
  started_ = e.elapsed_seconds();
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
  std::int64_t used = 0;
  return run_within(budget, pipeline_of(option, pipeline), problem, std::move(start), used);
}

Vector Steps::run_screened(const std::string& option, const std::string& pipeline,
                           const FleetProblem& problem, Vector start, std::optional<double> reach) {
  if (!reach) return run(option, pipeline, problem, std::move(start));
  const Budget budget = share();
  if (pipeline.empty()) return start;
  const PipelineSpec spec = pipeline_of(option, pipeline);
  const double start_cost = problem.evaluate(start);
  std::int64_t used = context_.evaluator().charge(1) ? 1 : 0;
  std::vector<bool> kept = pairs_within(problem, start, *reach, {});
  Vector x = start;
  for (int round = 0; round < kScreenRounds; ++round) {
    x = run_within(budget, spec, *problem.screened(kept), x, used);
    const std::vector<bool> violated = pairs_within(problem, x, 0.0, kept);
    if (flagged(violated) == flagged(kept)) break;
    kept = pairs_within(problem, x, *reach, violated);
  }
  used += context_.evaluator().charge(1) ? 1 : 0;
  return problem.evaluate(x) <= start_cost ? x : start;
}

Vector Steps::run_within(const Budget& budget, const PipelineSpec& spec, const Problem& problem,
                         Vector start, std::int64_t& used) {
  double best_cost = std::numeric_limits<double>::infinity();
  if (start.size() > 0) {
    best_cost = problem.evaluate(start);
    used += context_.evaluator().charge(1) ? 1 : 0;
  }
  Budget left = budget;
  if (left.evaluations) left.evaluations = *left.evaluations - used;
  if (left.seconds)
    left.seconds =
        std::max(*left.seconds - (context_.evaluator().elapsed_seconds() - started_), 0.0);
  if ((left.evaluations && *left.evaluations <= 0) || context_.evaluator().exhausted())
    return start;
  RunSettings settings;
  settings.seed = context_.random().bits();
  settings.pool = context_.evaluator().pool();
  settings.budget = spec.budget.tightened_by(left);
  std::vector<Vector> from;
  if (start.size() > 0) from.push_back(start);
  const Result r = run_pipeline(registry_, problem, spec, settings, from).result;
  context_.evaluator().charge(r.evaluations);
  used += r.evaluations;
  return r.best_x.size() > 0 && r.best_cost <= best_cost ? r.best_x : start;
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

// The defaults: alone, the lattice's four corridors polished by constrained SLSQP, so that a
// vehicle's first path is (nearly always) the best path it has alone; uav_path's recommended
// pipeline (campaigns/pipelines/uav.json) adds IPOPT's Newton steps, which need the Hessian's
// sparsity, and a vehicle's sub-problem (uav_path's plus the speed) does not declare it yet: its
// dense differences made a fleet's `alone` step 2-4 times slower. against and polish: constrained
// SLSQP, whose screen hands it only the rows near binding (a fleet's rows grow like K²·M).
constexpr const char* kAlone =
    R"([{"solver": "lattice"}, {"solver": "nlopt:LD_SLSQP", "starts": 4,)"
    R"( "options": {"constraints": "explicit", "screen": 2}}])";
constexpr const char* kRefiner =
    R"([{"solver": "nlopt:LD_SLSQP", "options": {"constraints": "explicit", "screen": 2}}])";

OptionSet PriorityPlanner::options() {
  return OptionSet()
      .text("alone", kAlone,
            "pipeline planning each vehicle by itself (text, or JSON with stage options)")
      .text("against", kRefiner,
            "pipeline replanning a vehicle against the vehicles before it; empty: none")
      .text("polish", kRefiner, "pipeline polishing every vehicle together; empty: none")
      .choice("order", "index", {"index", "longest_first"},
              "priority order: the scenario's, or the longest path alone first")
      .choice("polish_scope", "auto", {"auto", "fleet", "vehicle"},
              "the polish: every vehicle together (fleet), each vehicle in priority order "
              "against all the others (vehicle), or fleet up to 250 decision variables (auto)")
      .optional_real("pair_screen", Range::at_least(0.0),
                     "km: the steps against others and the polish see the separation rows of "
                     "the pairs within d + pair_screen of each other only, and repair the pairs "
                     "their answer violates (unset: every pair)");
}

PriorityPlanner::PriorityPlanner(const Options& o)
    : alone_(o.text("alone")),
      against_(o.text("against")),
      polish_(o.text("polish")),
      longest_first_(o.text("order") == "longest_first") {
  if (o.has("pair_screen")) pair_screen_ = o.real("pair_screen");
  polish_scope_ = o.text("polish_scope");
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
      << "; order: " << (longest_first_ ? "longest_first" : "index")
      << "; polish_scope: " << polish_scope_
      << "; pair_screen: " << (pair_screen_ ? std::to_string(*pair_screen_) : std::string("-"));
  return out.str();
}

Result PriorityPlanner::solve(const Problem& problem, const std::vector<Vector>& start,
                              Context& context) {
  const FleetProblem& fleet = fleet_of(problem);
  const FleetModel& m = *fleet.model();
  const int vehicles = m.vehicle_count();
  Vector x = start.empty() ? fleet.form().fixed() : problem.bounds().clamp(start.front());
  const bool joint = polish_scope_ == "fleet" ||
                     (polish_scope_ == "auto" && problem.dimension() <= kJointPolishLimit);
  Steps steps(context, 2 * vehicles - 1 + (joint ? 1 : vehicles));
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
    set_block(m, k,
              steps.run_screened("against", against_, *against, block_of(m, k, x), pair_screen_),
              x);
  }
  record(context, x, "priority");
  if (joint) {
    x = steps.run_screened("polish", polish_, fleet, x, pair_screen_);
  } else {
    for (const int k : order) {
      std::vector<int> others;
      for (const int other : order)
        if (other != k) others.push_back(other);
      const auto part = fleet.part(k, x, others);
      set_block(m, k, steps.run_screened("polish", polish_, *part, block_of(m, k, x), pair_screen_),
                x);
    }
  }
  record(context, x, "polish");
  return context.finish(StopReason::finished);
}

}  // namespace columba::fleet
