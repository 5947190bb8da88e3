#include "columba/record.hpp"

#include <cmath>
#include <set>

#include "columba/error.hpp"
#include "columba/version.hpp"

namespace columba {

nlohmann::json to_json(const Vector& x) {
  nlohmann::json array = nlohmann::json::array();
  for (Eigen::Index i = 0; i < x.size(); ++i) array.push_back(x[i]);
  return array;
}

Vector vector_from_json(const nlohmann::json& json, const std::string& where) {
  if (!json.is_array()) throw usage_error(where + ": expected an array of numbers");
  Vector x(static_cast<Eigen::Index>(json.size()));
  for (std::size_t i = 0; i < json.size(); ++i) {
    if (!json[i].is_number())
      throw usage_error(where + ": entry " + std::to_string(i) + " is not a number");
    x[static_cast<Eigen::Index>(i)] = json[i].get<double>();
  }
  return x;
}

namespace {

nlohmann::json plugin_versions(const Registry& registry, const RunDescription& run) {
  nlohmann::json plugins = nlohmann::json::array();
  std::set<std::string> listed;
  auto add = [&](ComponentKind kind, const std::string& name) {
    if (!listed.insert(name).second) return;
    const ComponentInfo& info = registry.find(kind, name);
    plugins.push_back({{"name", info.name},
                       {"kind", to_string(kind)},
                       {"version", info.version},
                       {"file", info.file.filename().string()}});
  };
  if (run.problem_is_plugin) add(ComponentKind::problem, run.problem);
  for (const auto& stage : run.pipeline.stages) add(ComponentKind::solver, stage.solver);
  return plugins;
}

nlohmann::json number_or_null(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

}  // namespace

nlohmann::json make_run_record(const Registry& registry, const Problem& problem,
                               const RunDescription& run, const PipelineResult& result) {
  const Result& r = result.result;
  nlohmann::json stages = nlohmann::json::array();
  nlohmann::json solver_options = nlohmann::json::array();
  for (const auto& stage : result.stages) {
    stages.push_back(to_json(stage));
    solver_options.push_back(stage.options);
  }
  nlohmann::json record;
  record["problem"] = run.problem;
  record["solver"] = run.pipeline.text();
  record["best_cost"] = number_or_null(r.best_cost);
  record["best_x"] = to_json(r.best_x);
  record["evaluations"] = r.evaluations;
  record["iterations"] = r.iterations;
  record["seconds"] = r.seconds;
  if (r.cost_seconds) record["cost_seconds"] = *r.cost_seconds;
  record["stop_reason"] = to_string(r.stop_reason);
  record["seed"] = run.seed;
  record["threads"] = run.threads;
  record["budget"] = to_json(run.budget);
  record["options"] = {
      {"problem",
       run.problem_is_plugin
           ? registry.resolve_options(ComponentKind::problem, run.problem, run.problem_options)
                 .json()
           : run.problem_options},
      {"solver", solver_options},
      {"pipeline_budget", to_json(run.pipeline.budget)}};
  record["plugins"] = plugin_versions(registry, run);
  record["columba_version"] = version();
  record["commit"] = build_commit();
  record["stages"] = stages;
  if (const auto best = problem.best_known_cost()) record["best_known_cost"] = *best;
  record["report"] = r.best_x.size() > 0 ? problem.report(r.best_x) : nlohmann::json(nullptr);
  record["trace"] = to_json(r.trace);
  return record;
}

}  // namespace columba
