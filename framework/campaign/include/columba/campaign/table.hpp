#pragma once
// The statistics of a campaign's results, one row per problem x pipeline, for `columba table`.
// Besides the run's own numbers (cost, time, evaluations), a row reads report keys of
// report_keys.hpp when every run has them: path_length, feasible, and the metrics below.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "columba/campaign/statistics.hpp"
#include "columba/campaign/text_table.hpp"

namespace columba::campaign {

// Report keys tabulated like the cost: a summary per row and a rank-sum test against the
// reference, Holm-corrected over the table's tests of that key (a family of its own, so that adding
// a metric never changes the cost's p-values). Today the smoothness of a path.
struct ReportMetric {
  const char* key;   // report_keys.hpp
  const char* name;  // in the columns' names: "max turn" gives "max turn (deg)", its mean over
                     // the runs, and "p max turn (Holm)"
  const char* unit;
};
const std::vector<ReportMetric>& tested_report_metrics();

struct MetricStatistics {
  Summary summary;
  std::optional<RankSumTest> test;  // against the reference, when it reports the key too
  std::optional<double> p_holm;
};

struct TableRow {
  std::string problem;   // label
  std::string pipeline;  // label
  Summary cost;
  Summary seconds;
  Summary evaluations;
  std::optional<Summary> path_length;    // from report.path_length, when every run has one
  std::optional<double> ratio_to_best;   // mean J / J_best, when the problem declares J_best != 0
  std::optional<double> feasible_share;  // from report.feasible, when every run has one
  // Mean over the runs of 1 − cost_seconds / seconds: the share of the run's time spent outside
  // the problem's own work, when every run timed it (a campaign's "time_cost").
  std::optional<double> outside_cost_share;
  std::optional<RankSumTest> test;  // against the reference pipeline on the same problem
  std::optional<double> p_holm;     // test.p, Holm-corrected across the whole table
  // One per tested_report_metrics(), in that order; empty where a run lacks the key.
  std::vector<std::optional<MetricStatistics>> metrics;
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

// One row per problem x pipeline with every statistic; a tested report metric adds its mean and its
// Holm-corrected p when some row has it, and "outside cost" follows the time when some row has
// outside_cost_share.
TextTable long_layout(const CampaignTable& table);
// The paper's Table 2: one row per pipeline; mean path length, mean cost and mean time (ms) with
// one column per problem under each.
TextTable paper_layout(const CampaignTable& table);

}  // namespace columba::campaign
