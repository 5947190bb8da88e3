#pragma once
// A pipeline's specification: its stages, each a solver with its options, budget and start
// count, and the pipeline's total budget (columba/pipeline.hpp tells what a pipeline is). Written
// on the command line as "aoqpio -> nlopt:LN_BOBYQA -> ceres:lm" or as JSON:
//
//   {"stages": [{"solver": "aoqpio", "options": {"Nc1": 150}},
//               {"solver": "nlopt:LN_BOBYQA", "budget": {"evaluations": 2000}, "starts": 3}],
//    "budget": {"seconds": 10}}
//
// (a bare array of stages is accepted too, and a stage may be a bare solver name). Unknown keys
// and bad values are usage errors naming the file and the valid keys. A stage's "starts" (JSON)
// or `--solver-opt N.starts=k` (command line) is the pipeline's own setting, not the solver's.
// So is "from" (StageSpec::from). In the text form a stage carries its own budget (and "starts",
// "from") in brackets after its name, with the JSON form's keys:
// "lattice[seconds=0.3] -> nlopt:LD_SLSQP[evaluations=5000,starts=4]".

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "columba/budget.hpp"

namespace columba {

struct StageSpec {
  std::string solver;
  nlohmann::json options = nlohmann::json::object();
  Budget budget;   // the stage's own budget, tightened by what is left of the pipeline's
  int starts = 1;  // start points refined one after another (multi-start)
  // Where the stage's start points come from: 0, the best point so far and its candidates; k,
  // the result and candidates of stage k (1-based, an earlier stage), so that two refiners can
  // polish the same points ("lattice -> nlopt:LD_SLSQP[starts=4] -> ipopt[starts=4,from=1]").
  int from = 0;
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

}  // namespace columba
