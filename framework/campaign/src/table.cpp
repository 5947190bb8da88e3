#include "columba/campaign/table.hpp"

#include <algorithm>
#include <limits>
#include <map>

#include "columba/campaign/report_keys.hpp"
#include "columba/error.hpp"

namespace columba::campaign {

namespace {

using Json = nlohmann::json;
using Records = std::vector<const Json*>;

std::string label(const Json& record, const char* key) {
  const auto it = record.find(key);
  if (it == record.end() || !it->is_string())
    throw usage_error(std::string("a result record has no \"") + key +
                      "\" (the file was not written by `columba bench`)");
  return it->get<std::string>();
}

double number(const Json& record, const char* key) {
  const auto it = record.find(key);
  if (it == record.end()) throw usage_error(std::string("a result record has no \"") + key + "\"");
  // best_cost is null when a run found no finite cost.
  return it->is_number() ? it->get<double>() : std::numeric_limits<double>::infinity();
}

const Json* report_value(const Json& record, const char* key) {
  const auto report = record.find("report");
  if (report == record.end() || !report->is_object()) return nullptr;
  const auto it = report->find(key);
  return it == report->end() ? nullptr : &*it;
}

std::vector<double> values(const Records& runs, const char* key) {
  std::vector<double> out;
  for (const Json* r : runs) out.push_back(number(*r, key));
  return out;
}

// A numeric report key of every run, or nothing when a run lacks it.
std::optional<std::vector<double>> report_numbers(const Records& runs, const char* key) {
  std::vector<double> out;
  for (const Json* r : runs) {
    const Json* v = report_value(*r, key);
    if (v == nullptr || !v->is_number()) return std::nullopt;
    out.push_back(v->get<double>());
  }
  return out;
}

std::optional<Summary> report_summary(const Records& runs, const char* key) {
  const auto numbers = report_numbers(runs, key);
  return numbers ? std::optional(summarise(*numbers)) : std::nullopt;
}

std::optional<double> feasible_share(const Records& runs) {
  double feasible = 0;
  for (const Json* r : runs) {
    const Json* v = report_value(*r, report_keys::feasible);
    if (v == nullptr || !v->is_boolean()) return std::nullopt;
    feasible += v->get<bool>() ? 1 : 0;
  }
  return feasible / static_cast<double>(runs.size());
}

std::optional<double> ratio_to_best(const Records& runs) {
  double sum = 0;
  for (const Json* r : runs) {
    const auto best = r->find("best_known_cost");
    if (best == r->end() || !best->is_number() || best->get<double>() == 0) return std::nullopt;
    sum += number(*r, "best_cost") / best->get<double>();
  }
  return sum / static_cast<double>(runs.size());
}

std::optional<double> outside_cost_share(const Records& runs) {
  double sum = 0;
  for (const Json* r : runs) {
    const auto cost = r->find("cost_seconds");
    const double seconds = number(*r, "seconds");
    if (cost == r->end() || !cost->is_number() || !(seconds > 0)) return std::nullopt;
    sum += 1.0 - cost->get<double>() / seconds;
  }
  return sum / static_cast<double>(runs.size());
}

TableRow make_row(const std::string& problem, const std::string& pipeline, const Records& runs) {
  TableRow row;
  row.problem = problem;
  row.pipeline = pipeline;
  row.cost = summarise(values(runs, "best_cost"));
  row.seconds = summarise(values(runs, "seconds"));
  row.evaluations = summarise(values(runs, "evaluations"));
  row.path_length = report_summary(runs, report_keys::path_length);
  row.ratio_to_best = ratio_to_best(runs);
  row.feasible_share = feasible_share(runs);
  row.outside_cost_share = outside_cost_share(runs);
  for (const ReportMetric& metric : tested_report_metrics()) {
    const auto summary = report_summary(runs, metric.key);
    row.metrics.push_back(summary ? std::optional(MetricStatistics{*summary, {}, {}})
                                  : std::nullopt);
  }
  return row;
}

void add_first_seen(std::vector<std::string>& list, const std::string& name) {
  if (std::find(list.begin(), list.end(), name) == list.end()) list.push_back(name);
}

std::string choose_reference(const std::vector<std::string>& pipelines, const std::string& wanted) {
  if (wanted.empty()) return pipelines.front();
  if (std::find(pipelines.begin(), pipelines.end(), wanted) != pipelines.end()) return wanted;
  std::string known;
  for (const auto& p : pipelines) known += (known.empty() ? "" : ", ") + p;
  throw usage_error("--reference " + wanted +
                    ": no such pipeline label in the results; known: " + known);
}

using Groups = std::map<std::pair<std::string, std::string>, Records>;

// The rank-sum test of every row's sample against the reference's on the same problem, with the
// p-values Holm-corrected over the family. sample() gives a group's values, or nothing; store()
// writes a row's test and corrected p.
template <class Sample, class Store>
void test_family(CampaignTable& table, const Groups& groups, Sample sample, Store store) {
  std::vector<double> p;
  std::vector<std::pair<TableRow*, RankSumTest>> tested;
  for (auto& row : table.rows) {
    const auto reference = groups.find({row.problem, table.reference});
    if (row.pipeline == table.reference || reference == groups.end()) continue;
    const auto x = sample(groups.at({row.problem, row.pipeline}));
    const auto y = sample(reference->second);
    if (!x || !y) continue;
    tested.emplace_back(&row, wilcoxon_rank_sum(*x, *y));
    p.push_back(tested.back().second.p);
  }
  const auto adjusted = holm(p);
  for (std::size_t i = 0; i < tested.size(); ++i)
    store(*tested[i].first, tested[i].second, adjusted[i]);
}

void add_tests(CampaignTable& table, const Groups& groups) {
  test_family(
      table, groups, [](const Records& runs) { return std::optional(values(runs, "best_cost")); },
      [](TableRow& row, const RankSumTest& test, double p_holm) {
        row.test = test;
        row.p_holm = p_holm;
      });
  const auto& metrics = tested_report_metrics();
  for (std::size_t m = 0; m < metrics.size(); ++m)
    test_family(
        table, groups, [&](const Records& runs) { return report_numbers(runs, metrics[m].key); },
        [m](TableRow& row, const RankSumTest& test, double p_holm) {
          row.metrics[m]->test = test;
          row.metrics[m]->p_holm = p_holm;
        });
}

std::string cell(const std::optional<double>& value, int digits = 6) {
  return value ? format_number(*value, digits) : "-";
}

std::string percent(const std::optional<double>& share) {
  return share ? format_number(100 * *share, 3) + "%" : "-";
}

const TableRow* find_row(const CampaignTable& table, const std::string& problem,
                         const std::string& pipeline) {
  for (const auto& row : table.rows)
    if (row.problem == problem && row.pipeline == pipeline) return &row;
  return nullptr;
}

bool any_row_times_the_cost(const CampaignTable& table) {
  return std::any_of(table.rows.begin(), table.rows.end(),
                     [](const TableRow& row) { return row.outside_cost_share.has_value(); });
}

bool any_row_has(const CampaignTable& table, std::size_t metric) {
  return std::any_of(table.rows.begin(), table.rows.end(),
                     [&](const TableRow& row) { return row.metrics[metric].has_value(); });
}

}  // namespace

const std::vector<ReportMetric>& tested_report_metrics() {
  static const std::vector<ReportMetric> metrics = {
      {report_keys::max_turn_deg, "max turn", "deg"},
      {report_keys::mean_turn_deg, "mean turn", "deg"},
      {report_keys::max_climb_deg, "max climb", "deg"}};
  return metrics;
}

CampaignTable build_table(const std::vector<Json>& records, const std::string& reference) {
  CampaignTable table;
  Groups groups;
  for (const auto& record : records) {
    const auto problem = label(record, "problem_label"), pipeline = label(record, "pipeline_label");
    add_first_seen(table.problems, problem);
    add_first_seen(table.pipelines, pipeline);
    groups[{problem, pipeline}].push_back(&record);
  }
  if (table.pipelines.empty()) throw usage_error("no results to tabulate");
  table.reference = choose_reference(table.pipelines, reference);
  for (const auto& problem : table.problems)
    for (const auto& pipeline : table.pipelines)
      if (const auto it = groups.find({problem, pipeline}); it != groups.end())
        table.rows.push_back(make_row(problem, pipeline, it->second));
  add_tests(table, groups);
  return table;
}

TextTable long_layout(const CampaignTable& table) {
  std::vector<std::string> header{"problem",
                                  "pipeline",
                                  "runs",
                                  "mean path length",
                                  "mean cost",
                                  "mean time (ms)",
                                  "std cost",
                                  "median cost",
                                  "best cost",
                                  "worst cost",
                                  "mean J/J_best",
                                  "feasible",
                                  "mean evaluations",
                                  "p vs " + table.reference,
                                  "p (Holm)"};
  const bool outside_cost = any_row_times_the_cost(table);
  const auto time_column =
      std::find(header.begin(), header.end(), "mean time (ms)") - header.begin();
  if (outside_cost) header.insert(header.begin() + time_column + 1, "outside cost");
  const auto& metrics = tested_report_metrics();
  std::vector<std::size_t> shown;
  for (std::size_t m = 0; m < metrics.size(); ++m) {
    if (!any_row_has(table, m)) continue;
    shown.push_back(m);
    header.push_back(std::string(metrics[m].name) + " (" + metrics[m].unit + ")");
    header.push_back(std::string("p ") + metrics[m].name + " (Holm)");
  }
  TextTable out(header);
  for (const auto& row : table.rows) {
    const auto mean_path =
        row.path_length ? std::optional<double>(row.path_length->mean) : std::nullopt;
    std::vector<std::string> cells{row.problem,
                                   row.pipeline,
                                   std::to_string(row.cost.count),
                                   cell(mean_path),
                                   format_number(row.cost.mean),
                                   format_number(1e3 * row.seconds.mean, 4),
                                   format_number(row.cost.std, 4),
                                   format_number(row.cost.median),
                                   format_number(row.cost.best),
                                   format_number(row.cost.worst),
                                   cell(row.ratio_to_best, 5),
                                   percent(row.feasible_share),
                                   format_number(row.evaluations.mean, 7),
                                   row.test ? format_number(row.test->p, 3) : "-",
                                   cell(row.p_holm, 3)};
    if (outside_cost)
      cells.insert(cells.begin() + time_column + 1, percent(row.outside_cost_share));
    for (const std::size_t m : shown) {
      const auto& statistics = row.metrics[m];
      cells.push_back(statistics ? format_number(statistics->summary.mean, 4) : "-");
      cells.push_back(statistics ? cell(statistics->p_holm, 3) : "-");
    }
    out.add_row(cells);
  }
  return out;
}

TextTable paper_layout(const CampaignTable& table) {
  struct Quantity {
    const char* name;
    std::string (*cell)(const TableRow&);
  };
  static const Quantity quantities[] = {
      {"path length",
       [](const TableRow& r) {
         return r.path_length ? format_number(r.path_length->mean, 7) : std::string("-");
       }},
      {"cost", [](const TableRow& r) { return format_number(r.cost.mean, 6); }},
      {"time (ms)", [](const TableRow& r) { return format_number(1e3 * r.seconds.mean, 4); }},
  };
  std::vector<std::string> header{"pipeline"};
  for (const auto& quantity : quantities)
    for (const auto& problem : table.problems)
      header.push_back(std::string(quantity.name) + " " + problem);
  TextTable out(header);
  for (const auto& pipeline : table.pipelines) {
    std::vector<std::string> cells{pipeline};
    for (const auto& quantity : quantities)
      for (const auto& problem : table.problems) {
        const TableRow* row = find_row(table, problem, pipeline);
        cells.push_back(row != nullptr ? quantity.cell(*row) : "-");
      }
    out.add_row(cells);
  }
  return out;
}

}  // namespace columba::campaign
