#include "view/view_input.hpp"

#include "cli_support.hpp"
#include "columba/campaign/results.hpp"
#include "columba/error.hpp"

namespace columba::cli {

namespace fs = std::filesystem;

namespace {

bool is_run_record(const nlohmann::json& json) {
  return json.is_object() && json.contains("problem") && json["problem"].is_string() &&
         json.contains("solver") && json["solver"].is_string() && json.contains("best_cost");
}

std::string campaign_title(const std::vector<nlohmann::json>& records, const fs::path& file) {
  const auto& first = records.front();
  if (first.contains("campaign") && first["campaign"].is_object() &&
      first["campaign"].contains("name") && first["campaign"]["name"].is_string())
    return "Campaign " + first["campaign"]["name"].get<std::string>();
  return file.string();
}

}  // namespace

nlohmann::json run_as_result_record(nlohmann::json record) {
  if (!record.contains("problem_label")) record["problem_label"] = record["problem"];
  if (!record.contains("pipeline_label")) record["pipeline_label"] = record["solver"];
  if (!record.contains("run")) record["run"] = 0;
  return record;
}

std::string run_title(const nlohmann::json& record) {
  return record["solver"].get<std::string>() + " on " + record["problem"].get<std::string>() +
         ", seed " + record.value("seed", nlohmann::json(0)).dump();
}

ViewInput read_view_input(const fs::path& input) {
  std::error_code ec;
  if (fs::is_directory(input, ec)) {
    const fs::path file = input / "results.jsonl";
    if (!fs::is_regular_file(file, ec))
      throw usage_error(input.string() + ": a folder without results.jsonl (`columba bench " +
                        "CAMPAIGN.json --out " + input.string() + "` writes one)");
    return read_view_input(file);
  }
  if (input.extension() == ".jsonl") {
    auto records = campaign::read_results(input);
    std::string title = campaign_title(records, input);
    return {std::move(records), std::move(title)};
  }
  const nlohmann::json json = read_json(input);
  if (!is_run_record(json))
    throw usage_error(input.string() +
                      ": not a run record (the JSON of `columba run --json`: \"problem\", "
                      "\"solver\", \"best_cost\", \"report\"); give a run record, a results.jsonl "
                      "or a results folder");
  return {{run_as_result_record(json)}, run_title(json)};
}

}  // namespace columba::cli
