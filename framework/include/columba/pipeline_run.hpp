#pragma once
// Running a pipeline (columba/pipeline.hpp tells what a pipeline is): run_pipeline and what it
// reports per stage and per start.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "columba/pipeline_spec.hpp"
#include "columba/registry.hpp"
#include "columba/result.hpp"
#include "columba/run.hpp"

namespace columba {

// The budget stage `stage` runs with, given what is `left` of the pipeline's: the stage's own
// budget within it, and of the wall time left a share, so that no stage is starved: a stage
// without seconds of its own gets an equal share among itself and the later stages without
// theirs, after the later stages' own seconds are set aside (when those take it all, an equal
// share among all the stages left); what a stage leaves unused carries on to the next. "a -> b"
// under 1 s gives a at most 0.5 s and b the rest; "a -> b[seconds=0.2]" gives a 0.8 s.
Budget stage_budget(const PipelineSpec& spec, std::size_t stage, const Budget& left);

// One start of a multi-start stage.
struct StartResult {
  double cost_in = 0.0;
  double cost_out = 0.0;
  std::int64_t evaluations = 0;
  StopReason stop_reason = StopReason::finished;
};

struct StageResult {
  std::string solver;
  std::string version;
  std::string summary;     // the solver's extra_info(): its settings in one line
  nlohmann::json options;  // after defaults
  double cost_in = 0.0;    // +inf for a cold start
  double cost_out = 0.0;
  std::int64_t evaluations = 0;
  std::int64_t iterations = 0;
  double seconds = 0.0;
  StopReason stop_reason = StopReason::finished;
  std::vector<StartResult> starts;     // one per start refined (a single entry for a plain stage)
  std::optional<double> cost_seconds;  // in the problem's work, when the run times it
  // Why the stage never ran ("no evaluations left in the pipeline's budget", "the target was
  // reached"); empty when it ran. A stage that does not run still has its row, with no
  // evaluations and cost_out = cost_in, so that nothing the user asked for vanishes silently.
  std::string not_run;
};

struct PipelineResult {
  Result result;  // totals over the stages; the trace is the stages' traces end to end
  std::vector<StageResult> stages;
};

// Every stage has its StageResult, in order, including those that did not run (see not_run).
// Stage k runs with seed derive_seed(settings.seed, {"stage"}, k) for k > 0 and settings.seed for
// the first, so a one-stage pipeline is exactly a plain run. Every solver is made, and its
// requirements checked, before the first stage starts.
PipelineResult run_pipeline(const Registry& registry, const Problem& problem,
                            const PipelineSpec& spec, const RunSettings& settings);
// The same with the first stage started from `start` (a global solver seeds its population with
// the points, a local one refines the first; a stage with "starts" refines several), as a later
// stage starts from the previous one's points. Empty: a cold start, exactly the call above. The
// points are not evaluated beforehand, so the first stage's cost_in stays +inf.
PipelineResult run_pipeline(const Registry& registry, const Problem& problem,
                            const PipelineSpec& spec, const RunSettings& settings,
                            const std::vector<Vector>& start);

nlohmann::json to_json(const StageResult& stage);

}  // namespace columba
