#pragma once
// The statistics of a campaign's results, one row per problem x pipeline, for `columba table`.
// Besides the run's own numbers (cost, time, evaluations), a row reads two report keys of
// report_keys.hpp when every run has them: path_length and feasible.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "columba/campaign/statistics.hpp"
#include "columba/campaign/text_table.hpp"

namespace columba::campaign {

struct TableRow {
  std::string problem;   // label
  std::string pipeline;  // label
  Summary cost;
  Summary seconds;
  Summary evaluations;
  std::optional<Summary> path_length;    // from report.path_length, when every run has one
  std::optional<double> ratio_to_best;   // mean J / J_best, when the problem declares J_best != 0
  std::optional<double> feasible_share;  // from report.feasible, when every run has one
  std::optional<RankSumTest> test;       // against the reference pipeline on the same problem
  std::optional<double> p_holm;          // test.p, Holm-corrected across the whole table
};

struct CampaignTable {
  std::string reference;
  std::vector<std::string> problems;   // in order of first appearance
  std::vector<std::string> pipelines;  // in order of first appearance
  std::vector<TableRow> rows;          // problem-major
};

// Groups records by their problem_label and pipeline_label. reference: a pipeline label, or empty
// for the first pipeline in the results; an unknown label is a usage error listing the known ones.
CampaignTable build_table(const std::vector<nlohmann::json>& records, const std::string& reference);

// One row per problem x pipeline with every statistic.
TextTable long_layout(const CampaignTable& table);
// The paper's Table 2: one row per pipeline; mean path length, mean cost and mean time (ms) with
// one column per problem under each.
TextTable paper_layout(const CampaignTable& table);

}  // namespace columba::campaign
