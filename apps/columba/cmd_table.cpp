// `columba table DIR/results.jsonl`: the statistics of a campaign per problem and pipeline.

#include <algorithm>
#include <iostream>

#include "cli_support.hpp"
#include "columba/campaign/ompl_log.hpp"
#include "columba/campaign/results.hpp"
#include "columba/campaign/table.hpp"
#include "columba/error.hpp"
#include "commands.hpp"

namespace columba::cli {

using campaign::build_table;
using campaign::CampaignTable;
using campaign::long_layout;
using campaign::paper_layout;
using campaign::read_results;
using campaign::TableRow;
using campaign::TextTable;

namespace {

struct TableArguments {
  std::string results;
  std::string reference;
  std::string format = "text";
  std::string layout = "long";
  std::string problem;               // --format ompl: the one problem label to write
  std::vector<std::string> columns;  // empty: every column of the layout
};

void print(const TextTable& table, const std::string& format) {
  if (format == "md") {
    table.print_markdown(std::cout);
  } else if (format == "csv") {
    table.print_csv(std::cout);
  } else {
    table.print(std::cout);
  }
}

void tabulate(const TableArguments& args) {
  if (args.format == "ompl") {
    campaign::write_ompl_log(read_results(args.results), args.problem, std::cout);
    return;
  }
  const CampaignTable table = build_table(read_results(args.results), args.reference);
  const TextTable laid_out = args.layout == "paper" ? paper_layout(table) : long_layout(table);
  print(args.columns.empty() ? laid_out : laid_out.with_columns(args.columns), args.format);
  if (args.layout == "long" && args.format != "csv")
    std::cout << "\np: two-sided Wilcoxon rank-sum test of the best costs against "
              << table.reference
              << " on the same problem (normal approximation, tie and continuity corrections); "
                 "p (Holm): Holm-corrected over the table's "
              << std::count_if(table.rows.begin(), table.rows.end(),
                               [](const TableRow& r) { return r.test.has_value(); })
              << " comparisons.\n";
}

}  // namespace

void add_table_command(CLI::App& app) {
  auto args = std::make_shared<TableArguments>();
  auto* cmd =
      app.add_subcommand("table", "Statistics of a campaign's results per problem and pipeline");
  add_results_argument(*cmd, args->results);
  cmd->add_option("--reference", args->reference,
                  "Pipeline label the others are tested against (default: the first in the file)");
  cmd->add_option("--format", args->format,
                  "Output format; ompl: OMPL's benchmark log of one problem, for "
                  "ompl_benchmark_statistics and Planner Arena")
      ->check(CLI::IsMember({"text", "md", "csv", "ompl"}))
      ->capture_default_str();
  cmd->add_option("--problem", args->problem,
                  "With --format ompl: the problem label to write (default: the only one)");
  cmd->add_option("--layout", args->layout,
                  "long: a row per problem x pipeline with every statistic; paper: Table 2 of the "
                  "paper (mean path length, cost and time per problem)")
      ->check(CLI::IsMember({"long", "paper"}))
      ->capture_default_str();
  cmd->add_option("--columns", args->columns,
                  "Only these columns, in this order, comma-separated as the header names them "
                  "(\"pipeline,mean cost,p (Holm)\")")
      ->delimiter(',');
  cmd->callback([args] { tabulate(*args); });
}

}  // namespace columba::cli
