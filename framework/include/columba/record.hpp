#pragma once
// The result record of one run, as `columba run --json` writes it and as every line of a
// campaign's results.jsonl holds it. Stable top-level keys: best_cost, best_x, evaluations,
// iterations, seconds, stop_reason, seed, budget, trace, options, plugins, commit, stages, report;
// and cost_seconds (in the problem's own work, also per stage) when the run timed it
// (RunSettings::time_cost).

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "columba/pipeline.hpp"
#include "columba/problem.hpp"
#include "columba/registry.hpp"

namespace columba {

struct RunDescription {
  std::string problem;
  nlohmann::json problem_options = nlohmann::json::object();
  PipelineSpec pipeline;
  std::uint64_t seed = 1;
  Budget budget;
  int threads = 1;
  // False for a problem that is no plugin (a class written in Python): it is recorded by its
  // name and problem_options as given, and left out of "plugins".
  bool problem_is_plugin = true;
};

nlohmann::json make_run_record(const Registry& registry, const Problem& problem,
                               const RunDescription& run, const PipelineResult& result);

// Eigen vector <-> JSON array, with every double round-tripping exactly.
nlohmann::json to_json(const Vector& x);
Vector vector_from_json(const nlohmann::json& json, const std::string& where);

}  // namespace columba
