#include "columba/campaign/spec.hpp"

#include <cstdio>
#include <set>

#include "columba/error.hpp"
#include "columba/random.hpp"

namespace columba::campaign {

namespace {

void check_keys(const nlohmann::json& object, const std::set<std::string>& valid,
                const std::string& where) {
  if (!object.is_object()) throw usage_error(where + ": expected a JSON object");
  for (const auto& [key, value] : object.items()) {
    if (valid.count(key)) continue;
    std::string list;
    for (const auto& name : valid) list += (list.empty() ? "" : ", ") + name;
    throw usage_error(where + ": unknown key \"" + key + "\"; valid keys: " + list);
  }
}

const nlohmann::json& required(const nlohmann::json& object, const std::string& key,
                               const std::string& where) {
  if (!object.contains(key)) throw usage_error(where + ": missing key \"" + key + "\"");
  return object[key];
}

std::string required_string(const nlohmann::json& object, const std::string& key,
                            const std::string& where) {
  const auto& value = required(object, key, where);
  if (!value.is_string() || value.get<std::string>().empty())
    throw usage_error(where + ": \"" + key + "\" must be a non-empty string");
  return value.get<std::string>();
}

nlohmann::json options_object(const nlohmann::json& object, const std::string& where) {
  if (!object.contains("options")) return nlohmann::json::object();
  if (!object["options"].is_object()) throw usage_error(where + ": \"options\" must be an object");
  return object["options"];
}

CampaignProblem problem_from_json(const nlohmann::json& json, const std::string& where) {
  check_keys(json, {"label", "problem", "options"}, where);
  return {required_string(json, "label", where), required_string(json, "problem", where),
          options_object(json, where)};
}

// "solver" text + "options" (object, or one object per stage).
PipelineSpec pipeline_from_text(const nlohmann::json& json, const std::string& where) {
  PipelineSpec spec = parse_pipeline(required_string(json, "solver", where));
  if (!json.contains("options")) return spec;
  const auto& options = json["options"];
  if (spec.stages.size() == 1) {
    spec.stages.front().options = options_object(json, where);
    return spec;
  }
  if (!options.is_array() || options.size() != spec.stages.size())
    throw usage_error(where + ": the pipeline '" + spec.text() + "' has " +
                      std::to_string(spec.stages.size()) +
                      " stages, so \"options\" must be an array of " +
                      std::to_string(spec.stages.size()) + " objects (one per stage, {} for none)");
  for (std::size_t k = 0; k < options.size(); ++k) {
    if (!options[k].is_object())
      throw usage_error(where + ": options[" + std::to_string(k) + "] must be an object");
    spec.stages[k].options = options[k];
  }
  return spec;
}

CampaignPipeline pipeline_from_json_entry(const nlohmann::json& json, const std::string& where) {
  check_keys(json, {"label", "solver", "options", "stages", "budget"}, where);
  CampaignPipeline pipeline{required_string(json, "label", where), {}};
  if (json.contains("solver") == json.contains("stages"))
    throw usage_error(where + ": give exactly one of \"solver\" (a pipeline text) and \"stages\"");
  if (json.contains("stages")) {
    if (json.contains("options"))
      throw usage_error(where + ": with \"stages\", options go inside each stage");
    nlohmann::json file_form = {{"stages", json["stages"]}};
    pipeline.spec = pipeline_from_json(file_form, where);
  } else {
    pipeline.spec = pipeline_from_text(json, where);
  }
  if (json.contains("budget")) pipeline.spec.budget = budget_from_json(json["budget"], where);
  return pipeline;
}

// Every run's key is built before the first starts (resume needs them all), so the total is
// bounded here, before anything is allocated for it.
void check_run_count(const Campaign& campaign, const std::string& where) {
  const auto cells =
      static_cast<std::int64_t>(campaign.problems.size() * campaign.pipelines.size());
  if (cells * campaign.runs > kMaxRuns)
    throw usage_error(where + ": " + std::to_string(campaign.problems.size()) + " problems x " +
                      std::to_string(campaign.pipelines.size()) + " pipelines x " +
                      std::to_string(campaign.runs) + " runs is " +
                      std::to_string(cells * campaign.runs) + " runs, more than the limit of " +
                      std::to_string(kMaxRuns) + " per campaign; split it into several campaigns");
}

template <typename Entry, typename Parse>
std::vector<Entry> labelled_list(const nlohmann::json& json, const std::string& key,
                                 const std::string& where, Parse parse) {
  const auto& list = required(json, key, where);
  if (!list.is_array() || list.empty())
    throw usage_error(where + ": \"" + key + "\" must be a non-empty array");
  std::vector<Entry> entries;
  std::set<std::string> labels;
  for (std::size_t i = 0; i < list.size(); ++i) {
    entries.push_back(parse(list[i], where + ": " + key + "[" + std::to_string(i) + "]"));
    if (!labels.insert(entries.back().label).second)
      throw usage_error(where + ": " + key + "[" + std::to_string(i) + "]: duplicate label \"" +
                        entries.back().label + "\"");
  }
  return entries;
}

// One paragraph of prose: a results page prints it as it is.
std::string description_of(const nlohmann::json& json, const std::string& where) {
  const std::string text = required_string(json, "description", where);
  if (text.find('\n') != std::string::npos)
    throw usage_error(where + ": \"description\" must be one paragraph, without line breaks");
  return text;
}

}  // namespace

std::vector<RunKey> Campaign::all_runs() const {
  std::vector<RunKey> keys;
  for (std::size_t p = 0; p < problems.size(); ++p)
    for (std::size_t s = 0; s < pipelines.size(); ++s)
      for (std::int64_t r = 0; r < runs; ++r) keys.push_back({p, s, r});
  return keys;
}

std::uint64_t Campaign::seed_of(const RunKey& key) const {
  return derive_seed(seed, {problems.at(key.problem).label, pipelines.at(key.pipeline).label},
                     static_cast<std::uint64_t>(key.run));
}

std::string Campaign::hash() const {
  nlohmann::json content = source;
  content.erase("runs");
  content.erase("description");
  char text[17];
  std::snprintf(text, sizeof text, "%016llx",
                static_cast<unsigned long long>(hash_text(content.dump())));
  return text;
}

Campaign campaign_from_json(const nlohmann::json& json, const std::string& where) {
  check_keys(
      json, {"name", "description", "runs", "seed", "problems", "pipelines", "budget", "time_cost"},
      where);
  Campaign campaign;
  campaign.source = json;
  campaign.name = required_string(json, "name", where);
  if (json.contains("description")) campaign.description = description_of(json, where);
  const auto& runs = required(json, "runs", where);
  if (!runs.is_number_integer() || runs.get<std::int64_t>() < 1 ||
      runs.get<std::int64_t>() > kMaxRunsPerCell)
    throw usage_error(where + ": \"runs\" must be an integer in [1, " +
                      std::to_string(kMaxRunsPerCell) + "], got " + runs.dump());
  campaign.runs = runs.get<std::int64_t>();
  const auto& seed = required(json, "seed", where);
  if (!seed.is_number_unsigned() && !(seed.is_number_integer() && seed.get<std::int64_t>() >= 0))
    throw usage_error(where + ": \"seed\" must be a non-negative integer");
  campaign.seed = seed.get<std::uint64_t>();
  campaign.problems = labelled_list<CampaignProblem>(json, "problems", where, problem_from_json);
  campaign.pipelines =
      labelled_list<CampaignPipeline>(json, "pipelines", where, pipeline_from_json_entry);
  if (json.contains("budget"))
    campaign.budget = budget_from_json(json["budget"], where + ": budget");
  if (json.contains("time_cost")) {
    if (!json["time_cost"].is_boolean())
      throw usage_error(where + ": \"time_cost\" must be true or false, got " +
                        json["time_cost"].dump());
    campaign.time_cost = json["time_cost"].get<bool>();
  }
  check_run_count(campaign, where);
  return campaign;
}

void check_against_registry(const Campaign& campaign, const Registry& registry) {
  auto check = [&](const std::string& what, ComponentKind kind, const std::string& name,
                   const nlohmann::json& options) {
    try {
      registry.resolve_options(kind, name, options);
    } catch (const Error& e) {
      throw Error("campaign '" + campaign.name + "', " + what + ": " + e.what(),
                  e.is_usage() ? Error::Kind::usage : Error::Kind::failure);
    }
  };
  for (const auto& problem : campaign.problems)
    check("problem '" + problem.label + "'", ComponentKind::problem, problem.problem,
          problem.options);
  for (const auto& pipeline : campaign.pipelines)
    for (std::size_t k = 0; k < pipeline.spec.stages.size(); ++k)
      check("pipeline '" + pipeline.label + "' stage " + std::to_string(k + 1),
            ComponentKind::solver, pipeline.spec.stages[k].solver, pipeline.spec.stages[k].options);
}

}  // namespace columba::campaign
