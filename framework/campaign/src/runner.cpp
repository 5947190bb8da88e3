#include "columba/campaign/runner.hpp"

#include "columba/error.hpp"
#include "columba/pipeline.hpp"
#include "columba/record.hpp"

namespace columba::campaign {

namespace {

std::string identity(const std::string& problem, const std::string& pipeline, std::int64_t run) {
  return problem + " / " + pipeline + " / " + std::to_string(run);
}

}  // namespace

CampaignRunner::CampaignRunner(const Campaign& campaign, const Registry& registry)
    : campaign_(campaign), registry_(registry) {
  for (const auto& problem : campaign.problems)
    problems_.push_back(registry.make_problem(problem.problem, problem.options));
}

nlohmann::json CampaignRunner::run(const RunKey& key, ThreadPool* pool, Observer* observer) const {
  const CampaignProblem& problem = campaign_.problems.at(key.problem);
  const CampaignPipeline& pipeline = campaign_.pipelines.at(key.pipeline);
  const RunDescription description{problem.problem,  problem.options,
                                   pipeline.spec,    campaign_.seed_of(key),
                                   campaign_.budget, pool != nullptr ? pool->size() : 1};
  RunSettings settings{description.seed, description.budget, pool, {}, campaign_.time_cost};
  if (observer != nullptr) settings.observers.push_back(observer);
  const PipelineResult result =
      run_pipeline(registry_, *problems_[key.problem], description.pipeline, settings);
  nlohmann::json record = make_run_record(registry_, *problems_[key.problem], description, result);
  record["problem_label"] = problem.label;
  record["pipeline_label"] = pipeline.label;
  record["run"] = key.run;
  record["campaign"] = {{"name", campaign_.name}, {"hash", campaign_.hash()}};
  return record;
}

std::string run_identity(const nlohmann::json& record, const std::string& where) {
  const auto problem = record.find("problem_label");
  const auto pipeline = record.find("pipeline_label");
  const auto run = record.find("run");
  if (problem == record.end() || !problem->is_string() || pipeline == record.end() ||
      !pipeline->is_string() || run == record.end() || !run->is_number_integer())
    throw usage_error(where +
                      ": a record without problem_label, pipeline_label and run (not "
                      "written by `columba bench`)");
  return identity(problem->get<std::string>(), pipeline->get<std::string>(),
                  run->get<std::int64_t>());
}

std::string run_identity(const Campaign& campaign, const RunKey& key) {
  return identity(campaign.problems.at(key.problem).label,
                  campaign.pipelines.at(key.pipeline).label, key.run);
}

}  // namespace columba::campaign
