#pragma once
// What a run returns: the best point, what it cost, why it stopped, and the convergence trace.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "columba/types.hpp"

namespace columba {

enum class StopReason {
  finished,          // the solver ran its own course (its iteration schedule, say)
  converged,         // a local method met its tolerance (xtol, ftol, gradient)
  evaluations,       // the evaluation budget
  iterations,        // the iteration budget
  seconds,           // the wall-clock budget
  target,            // a cost at or below the target was found
  observer,          // an observer asked to stop
  roundoff_limited,  // a local method could not progress further in floating point
  failure,           // the method gave up (NLopt's generic failure, a Ceres failure)
};

const char* to_string(StopReason reason);
StopReason stop_reason_from_string(const std::string& text);

// One row per iteration. population and phase are filled by solvers that have them (the pigeon
// solvers: population size and "map-compass" | "landmark"), so figures can mark phase changes.
struct TraceRow {
  std::int64_t iteration = 0;
  std::int64_t evaluations = 0;
  double best_cost = 0.0;
  std::int64_t population = 0;
  std::string phase;
};

struct Result {
  Vector best_x;
  double best_cost = 0.0;
  std::int64_t evaluations = 0;
  std::int64_t iterations = 0;
  double seconds = 0.0;
  StopReason stop_reason = StopReason::finished;
  std::vector<TraceRow> trace;
  // Other good points the solver ended with, best first, each distinct from best_x and from one
  // another (see distinct_points() in columba/context.hpp): a swarm's last population holds several
  // basins, and a pipeline's multi-start stage polishes them too.
  std::vector<Vector> candidates;
  std::vector<double> candidate_costs;  // their costs, in the same order
  // Seconds spent in the problem's own work (RunSettings::time_cost); empty when not timed.
  std::optional<double> cost_seconds;
};

nlohmann::json to_json(const TraceRow& row);
nlohmann::json to_json(const std::vector<TraceRow>& trace);
std::vector<TraceRow> trace_from_json(const nlohmann::json& json);

// Writes the trace as CSV: iteration,evaluations,best_cost,population,phase.
void write_trace_csv(const std::vector<TraceRow>& trace, const std::string& path);

}  // namespace columba
