#pragma once
// What `columba view` reads: a run record (`columba run --json`), a results.jsonl, or a results
// folder (its results.jsonl), as result records with problem and pipeline labels.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace columba::cli {

struct ViewInput {
  std::vector<nlohmann::json> records;  // each with problem_label and pipeline_label
  std::string title;
};

// A results file is read as `columba table` reads it (campaign/results.hpp: a malformed line is
// a usage error naming the file and line).
ViewInput read_view_input(const std::filesystem::path& input);

// The record of one `columba run` as a campaign of one run: its problem and solver as the labels.
nlohmann::json run_as_result_record(nlohmann::json record);
// The title of a page of one run.
std::string run_title(const nlohmann::json& record);

}  // namespace columba::cli
