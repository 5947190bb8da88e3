#pragma once
// Pipelines: a global solver followed by local refiners, each stage starting from the previous
// stage's best point. Written on the command line as "aoqpio -> nlopt:LN_BOBYQA -> ceres:lm" or as
// JSON:
//
//   {"stages": [{"solver": "aoqpio", "options": {"Nc1": 150}},
//               {"solver": "nlopt:LN_BOBYQA", "budget": {"evaluations": 2000}}],
//    "budget": {"seconds": 10}}
//
// (a bare array of stages is accepted too). The result is never worse than any stage's input: a
// stage that makes things worse is recorded but its point is not kept.
//
// Each stage after the first starts from the previous stage's best point (a global solver puts it
// in its population, a local one refines it). A stage with "starts": k (JSON) or
// `--solver-opt N.starts=k` (command line) is given the previous stage's candidates
// (Result::candidates) after it and refines each of the first k of those start points in turn,
// within the stage's budget (each start gets an equal share of what is left), keeping the best;
// the other answers become its candidates.
//
// Budgets: the pipeline's total (--budget-evals, --budget-seconds, or "budget" at the top of the
// JSON form) caps the sum of the stages; a stage's own "budget" caps that stage within what is
// left, so {"stages": [{"solver": "lattice", "budget": {"evaluations": 20000}}, "nlopt:LD_SLSQP"],
// "budget": {"evaluations": 60000}} leaves the refiner at least 40 000. In the text form a stage
// carries its own budget (and "starts") in brackets after its name, with the JSON form's keys:
// "lattice[seconds=0.3] -> nlopt:LD_SLSQP[evaluations=5000,starts=4]".
//
// Wall time is shared out so that no stage is starved: of the seconds left, a stage without
// seconds of its own gets an equal share among itself and the later stages without theirs, after
// the later stages' own seconds are set aside (when those take it all, an equal share among all the
// stages left); what a stage leaves unused carries on to the next.
// "a -> b" under 1 s gives a at most 0.5 s and b the rest; "a -> b[seconds=0.2]" gives a 0.8 s.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "columba/budget.hpp"
#include "columba/registry.hpp"
#include "columba/result.hpp"
#include "columba/run.hpp"

namespace columba {

struct StageSpec {
  std::string solver;
  nlohmann::json options = nlohmann::json::object();
  Budget budget;   // the stage's own budget, tightened by what is left of the pipeline's
  int starts = 1;  // start points refined one after another (multi-start)
};

struct PipelineSpec {
  std::vector<StageSpec> stages;
  Budget budget;  // the pipeline total

  std::string text() const;  // "aoqpio -> ceres:lm"
};

// "a -> b -> c" (spaces optional), each stage NAME or NAME[KEY=NUMBER,...] (above). An empty stage,
// an unknown key or a value that is not a number is a usage error.
PipelineSpec parse_pipeline(const std::string& text);
// The JSON form above; `where` names the file in error messages.
PipelineSpec pipeline_from_json(const nlohmann::json& json, const std::string& where);
nlohmann::json to_json(const PipelineSpec& spec);

// Applies "KEY=VALUE" command-line options to a pipeline: in a one-stage pipeline KEY=VALUE goes to
// that stage; in a longer one the key must name its stage, by 1-based index or solver name:
// "1.Nc1=100", "ceres:lm.max_iterations=50".
void apply_stage_options(PipelineSpec& spec, const nlohmann::json& key_values);

// The budget stage `stage` runs with, given what is `left` of the pipeline's: the stage's own
// budget within it, and of the wall time left the share described above.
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

nlohmann::json to_json(const StageResult& stage);

}  // namespace columba
