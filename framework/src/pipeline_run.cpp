// Running a pipeline: its stages in turn, each from the previous best, within the budgets.

#include "columba/pipeline_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <optional>
#include <string>
#include <vector>

#include "columba/error.hpp"
#include "columba/random.hpp"

namespace columba {

namespace {

Budget remaining_of(const Budget& total, std::int64_t evaluations_used, double seconds_used) {
  Budget left = total;
  if (left.evaluations) left.evaluations = *left.evaluations - evaluations_used;
  if (left.seconds) left.seconds = *left.seconds - seconds_used;
  // left.iterations stays whole: each stage gets it, as solvers count iterations differently
  return left;
}

void append_trace(std::vector<TraceRow>& all, const Result& stage, const std::string& solver,
                  bool label_phase, std::int64_t evaluation_offset, std::int64_t iteration_offset) {
  const double best_before =
      all.empty() ? std::numeric_limits<double>::infinity() : all.back().best_cost;
  for (TraceRow row : stage.trace) {
    row.iteration += iteration_offset;
    row.evaluations += evaluation_offset;
    row.best_cost = std::min(row.best_cost, best_before);
    if (label_phase && row.phase.empty()) row.phase = solver;
    all.push_back(std::move(row));
  }
}

// Runs a stage once from its first start point, or (starts > 1) once from each of its first
// `starts` start points with an equal share of what is left of its budget, keeping the best; the
// other answers become the candidates, best first.
// Nothing when not even the first start has any budget left.
std::optional<Result> run_stage(const Problem& problem, Solver& solver,
                                const std::vector<Vector>& start,
                                const std::vector<double>& start_costs, int starts,
                                const RunSettings& settings, std::vector<StartResult>& records) {
  const std::size_t count =
      start.empty() ? 1 : std::min(start.size(), static_cast<std::size_t>(starts));
  const auto clock_start = std::chrono::steady_clock::now();
  std::vector<Result> results;
  std::int64_t evaluations = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const double used =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count();
    Budget share = remaining_of(settings.budget, evaluations, used);
    const auto parts = static_cast<double>(count - i);
    if (share.evaluations)
      share.evaluations = *share.evaluations / static_cast<std::int64_t>(count - i);
    if (share.seconds) share.seconds = *share.seconds / parts;
    if ((share.evaluations && *share.evaluations <= 0) || (share.seconds && *share.seconds <= 0))
      break;
    RunSettings one = settings;
    one.budget = share;
    std::vector<Vector> from;
    if (!start.empty()) from = count == 1 ? start : std::vector<Vector>{start[i]};
    const double cost_in = start.empty() ? std::numeric_limits<double>::infinity() : start_costs[i];
    results.push_back(run_solver(problem, solver, from, one));
    evaluations += results.back().evaluations;
    records.push_back({cost_in, results.back().best_cost, results.back().evaluations,
                       results.back().stop_reason});
  }
  if (results.empty()) return std::nullopt;
  std::size_t best = 0;
  for (std::size_t i = 1; i < results.size(); ++i)
    if (results[i].best_cost < results[best].best_cost) best = i;
  Result out = results[best];
  if (results.size() > 1) {
    out.evaluations = evaluations;
    if (settings.time_cost) {
      out.cost_seconds = 0.0;
      for (const Result& r : results) *out.cost_seconds += r.cost_seconds.value_or(0.0);
    }
    out.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count();
    out.candidates.clear();
    std::vector<std::size_t> order(results.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return results[a].best_cost < results[b].best_cost;
    });
    out.candidate_costs.clear();
    for (const std::size_t i : order) {
      if (i == best) continue;
      out.candidates.push_back(results[i].best_x);
      out.candidate_costs.push_back(results[i].best_cost);
    }
  }
  return out;
}

// The points a stage after the first starts from: the previous stage's best and, for a
// multi-start stage, its candidates after it, with their costs.
struct StagePoints {
  std::vector<Vector> points;
  std::vector<double> costs;
};

// The result a stage starts from: the pipeline's best so far, or the stage `from` names when it
// ran (StageSpec::from).
const Result& source_of(const StageSpec& stage, const Result& best_so_far,
                        const std::vector<std::optional<Result>>& stage_results) {
  if (stage.from < 1 || stage.from > static_cast<int>(stage_results.size())) return best_so_far;
  const auto& named = stage_results[static_cast<std::size_t>(stage.from - 1)];
  return named ? *named : best_so_far;
}

StagePoints points_after(const Result& previous, int starts) {
  StagePoints out{{previous.best_x}, {previous.best_cost}};
  if (starts > 1) {
    out.points.insert(out.points.end(), previous.candidates.begin(), previous.candidates.end());
    out.costs.insert(out.costs.end(), previous.candidate_costs.begin(),
                     previous.candidate_costs.end());
  }
  return out;
}

// A stage's row before it runs: who it is, and cost_out = cost_in until it improves on it.
StageResult describe_stage(const Registry& registry, const StageSpec& spec, const Solver& solver,
                           double cost_in) {
  StageResult record;
  record.solver = spec.solver;
  record.version = registry.find(ComponentKind::solver, record.solver).version;
  record.summary = solver.extra_info();
  record.options =
      registry.resolve_options(ComponentKind::solver, spec.solver, spec.options).json();
  record.cost_in = cost_in;
  record.cost_out = cost_in;
  return record;
}

// Why stage k cannot start with what is left of the pipeline's budget (and the stop reason it
// gets); "" when it can.
std::string why_not_run(const Budget& left, const Budget& total, double best_cost, std::size_t k,
                        StopReason& reason) {
  if (left.evaluations && *left.evaluations <= 0) {
    reason = StopReason::evaluations;
    return "no evaluations left: the stages before it spent all " +
           std::to_string(*total.evaluations) + " of the budget";
  }
  if (left.seconds && *left.seconds <= 0) {
    reason = StopReason::seconds;
    if (k == 0)
      return "no time left: the time budget of " + nlohmann::json(*total.seconds).dump() +
             " s ran out while the pipeline was set up, before its first stage; give more time";
    return "no time left: the stages before it spent the " + nlohmann::json(*total.seconds).dump() +
           " s of the budget";
  }
  if (k > 0 && total.target && best_cost <= *total.target) {
    reason = StopReason::target;
    return "the target cost was reached before it";
  }
  return {};
}

}  // namespace

// When the later stages' own seconds take all that is left, each stage left gets an equal share.
Budget stage_budget(const PipelineSpec& spec, std::size_t k, const Budget& left) {
  Budget budget = spec.stages[k].budget.tightened_by(left);
  if (!left.seconds || spec.stages[k].budget.seconds) return budget;
  double reserved = 0.0;
  int sharing = 1;
  for (std::size_t later = k + 1; later < spec.stages.size(); ++later) {
    const auto& own = spec.stages[later].budget.seconds;
    if (own) {
      reserved += *own;
    } else {
      ++sharing;
    }
  }
  const double unreserved = *left.seconds - reserved;
  const double stages_left = static_cast<double>(spec.stages.size() - k);
  budget.seconds = unreserved > 0.0 ? unreserved / sharing : *left.seconds / stages_left;
  return budget;
}

PipelineResult run_pipeline(const Registry& registry, const Problem& problem,
                            const PipelineSpec& spec, const RunSettings& settings) {
  return run_pipeline(registry, problem, spec, settings, {});
}

PipelineResult run_pipeline(const Registry& registry, const Problem& problem,
                            const PipelineSpec& spec, const RunSettings& settings,
                            const std::vector<Vector>& first_start) {
  if (spec.stages.empty()) throw usage_error("empty pipeline");
  std::vector<std::shared_ptr<Solver>> solvers;
  for (std::size_t k = 0; k < spec.stages.size(); ++k) {
    solvers.push_back(registry.make_solver(spec.stages[k].solver, spec.stages[k].options));
    check_requirements(*solvers.back(), problem, k > 0 || !first_start.empty());
  }
  const Budget total = spec.budget.tightened_by(settings.budget);
  const auto clock_start = std::chrono::steady_clock::now();
  PipelineResult out;
  Result& result = out.result;
  result.best_cost = std::numeric_limits<double>::infinity();
  if (settings.time_cost) result.cost_seconds = 0.0;
  std::vector<std::optional<Result>> stage_results(spec.stages.size());
  for (std::size_t k = 0; k < spec.stages.size(); ++k) {
    const double used =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count();
    const Budget left = remaining_of(total, result.evaluations, used);
    StageResult record = describe_stage(registry, spec.stages[k], *solvers[k], result.best_cost);
    record.not_run = why_not_run(left, total, result.best_cost, k, record.stop_reason);
    if (!record.not_run.empty()) {
      if (k == 0) result.stop_reason = record.stop_reason;  // nothing ran: the budget stopped it
      out.stages.push_back(std::move(record));
      continue;
    }
    RunSettings stage_settings = settings;
    stage_settings.seed = k == 0 ? settings.seed : derive_seed(settings.seed, {"stage"}, k);
    stage_settings.budget = stage_budget(spec, k, left);
    const StagePoints start =
        k == 0
            ? StagePoints{first_start, std::vector<double>(first_start.size(),
                                                           std::numeric_limits<double>::infinity())}
            : points_after(source_of(spec.stages[k], result, stage_results), spec.stages[k].starts);
    std::vector<StartResult> starts;
    const auto ran = run_stage(problem, *solvers[k], start.points, start.costs,
                               spec.stages[k].starts, stage_settings, starts);
    if (!ran) {
      record.not_run = "its " + std::to_string(spec.stages[k].starts) +
                       " starts would get less than one evaluation each";
      record.stop_reason = StopReason::evaluations;
      out.stages.push_back(std::move(record));
      continue;
    }
    const Result& stage = *ran;
    stage_results[k] = stage;
    record.cost_out = stage.best_cost;
    record.evaluations = stage.evaluations;
    record.iterations = stage.iterations;
    record.seconds = stage.seconds;
    record.stop_reason = stage.stop_reason;
    record.starts = std::move(starts);
    record.cost_seconds = stage.cost_seconds;
    out.stages.push_back(record);

    append_trace(result.trace, stage, record.solver, spec.stages.size() > 1, result.evaluations,
                 result.iterations);
    if (stage.best_cost < result.best_cost) {
      result.best_cost = stage.best_cost;
      result.best_x = stage.best_x;
      result.candidates = stage.candidates;
      result.candidate_costs = stage.candidate_costs;
    }
    result.evaluations += stage.evaluations;
    result.iterations += stage.iterations;
    if (result.cost_seconds) *result.cost_seconds += stage.cost_seconds.value_or(0.0);
    result.stop_reason = stage.stop_reason;
  }
  result.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count();
  return out;
}

namespace {

nlohmann::json finite_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

nlohmann::json starts_json(const std::vector<StartResult>& starts) {
  nlohmann::json all = nlohmann::json::array();
  for (const StartResult& s : starts)
    all.push_back({{"cost_in", finite_or_null(s.cost_in)},
                   {"cost_out", finite_or_null(s.cost_out)},
                   {"evaluations", s.evaluations},
                   {"stop_reason", to_string(s.stop_reason)}});
  return all;
}

}  // namespace

nlohmann::json to_json(const StageResult& stage) {
  nlohmann::json json = {{"solver", stage.solver},
                         {"version", stage.version},
                         {"summary", stage.summary},
                         {"options", stage.options},
                         {"cost_in", finite_or_null(stage.cost_in)},
                         {"cost_out", finite_or_null(stage.cost_out)},
                         {"evaluations", stage.evaluations},
                         {"iterations", stage.iterations},
                         {"seconds", stage.seconds},
                         {"stop_reason", to_string(stage.stop_reason)},
                         {"starts", starts_json(stage.starts)}};
  if (!stage.not_run.empty()) json["not_run"] = stage.not_run;
  if (stage.cost_seconds) json["cost_seconds"] = *stage.cost_seconds;
  return json;
}

}  // namespace columba
