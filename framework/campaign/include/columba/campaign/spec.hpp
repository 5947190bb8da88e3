#pragma once
// A campaign: problems x pipelines x runs, with one master seed. The file format:
//
//   {"name": "paper", "description": "The paper's experiment: ...", "runs": 40, "seed": 2019,
//    "problems":  [{"label": "map1", "problem": "uav_path", "options": {"map": "map1"}}],
//    "pipelines": [{"label": "AOQPIO", "solver": "aoqpio", "options": {"Nc1": 150}},
//                  {"label": "AOQPIO+BOBYQA", "solver": "aoqpio -> nlopt:LN_BOBYQA",
//                   "options": [{"Nc1": 150}, {}]},
//                  {"label": "PSO+LM", "stages": [{"solver": "pso"},
//                                                 {"solver": "ceres:lm", "budget": {"evaluations":
//                                                 5000}}]}],
//    "budget": {"evaluations": null, "seconds": null, "iterations": null, "target": null},
//    "time_cost": true}
//
// A pipeline is either "solver" (a pipeline text) with "options" (an object for a one-stage
// pipeline, an array of one object per stage for a longer one), or "stages" in the pipeline-file
// form of pipeline.hpp (each stage with its own options and budget). Either may carry a "budget"
// for the pipeline's total. The campaign's "budget" applies to every run. "time_cost" (false by
// default) times the problem's own work in every run (RunSettings::time_cost), so that each
// record carries cost_seconds and `columba table` the share of time outside the cost. Labels
// must be unique and non-empty; unknown keys are usage errors. "description" (optional) is one
// paragraph saying what the campaign tests, for its results page (`columba report`); being prose,
// it takes no part in the hash or in the check on resume.
//
// Sizes: "runs" is at most kMaxRunsPerCell, and problems x pipelines x runs at most kMaxRuns (each
// run's key is held in memory from the start; a million runs of even 0.1 s is more than a day).

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "columba/budget.hpp"
#include "columba/pipeline.hpp"
#include "columba/registry.hpp"

namespace columba::campaign {

inline constexpr std::int64_t kMaxRunsPerCell = 100000;
inline constexpr std::int64_t kMaxRuns = 1000000;

struct CampaignProblem {
  std::string label;
  std::string problem;
  nlohmann::json options = nlohmann::json::object();
};

struct CampaignPipeline {
  std::string label;
  PipelineSpec spec;
};

// One run of the campaign: which problem, which pipeline, which repetition.
struct RunKey {
  std::size_t problem = 0;
  std::size_t pipeline = 0;
  std::int64_t run = 0;
};

struct Campaign {
  std::string name;
  std::string description;  // empty when the file has none
  std::int64_t runs = 1;
  std::uint64_t seed = 1;
  std::vector<CampaignProblem> problems;
  std::vector<CampaignPipeline> pipelines;
  Budget budget;
  bool time_cost = false;
  nlohmann::json source;  // the file's content as parsed: what is stored and compared on resume

  // Every run in the fixed global order: problem, then pipeline, then run index.
  std::vector<RunKey> all_runs() const;
  // derive_seed(seed, {problem label, pipeline label}, run): adding a problem or a pipeline
  // never changes the seeds of the others.
  std::uint64_t seed_of(const RunKey& key) const;
  // A 16-hex-digit hash of the content without "runs" and "description", so that records written
  // before the run count was raised or the prose was edited keep the campaign's hash.
  std::string hash() const;
};

// Parses and validates the format above; `where` names the file in messages.
Campaign campaign_from_json(const nlohmann::json& json, const std::string& where);
// Checks, before any run starts, that every problem and solver exists and that every option
// resolves, so that a typo fails in the first second rather than after an hour.
void check_against_registry(const Campaign& campaign, const Registry& registry);

}  // namespace columba::campaign
