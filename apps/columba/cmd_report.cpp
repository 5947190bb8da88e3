// `columba report DIR/results.jsonl --campaign FILE --out PAGE.md`: a campaign's results page,
// written from its results alone: the campaign's description, one provenance line, a table and
// the figures per problem, and what the statistics say, in sentences built from the numbers.

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>
#include <tuple>

#include "cli_support.hpp"
#include "columba/campaign/findings.hpp"
#include "columba/campaign/provenance.hpp"
#include "columba/campaign/results.hpp"
#include "columba/campaign/spec.hpp"
#include "columba/campaign/statistics.hpp"
#include "columba/campaign/table.hpp"
#include "columba/error.hpp"
#include "commands.hpp"
#include "plot/data.hpp"
#include "plot/figures.hpp"
#include "plot/gnuplot.hpp"

namespace columba::cli {

using campaign::Campaign;
using campaign::CampaignTable;

namespace {

namespace fs = std::filesystem;

struct ReportArguments {
  std::string results;
  std::string campaign_file;
  std::string out;
  std::string figures;  // default: figures/NAME beside the page
  std::string reference;
  std::string command;  // default: the `columba bench` that writes `results`
  bool no_figures = false;

  fs::path figure_folder(const Campaign& campaign) const {
    return figures.empty() ? fs::path(out).parent_path() / "figures" / campaign.name
                           : fs::path(figures);
  }
  std::string bench_command() const {
    if (!command.empty()) return command;
    return "columba bench " + campaign_file + " --out " + fs::path(results).parent_path().string();
  }
};

// The page's table columns, of those `columba table` gives (long layout); a column no row fills
// is left out.
const std::vector<std::string> kPageColumns = {
    "pipeline",      "runs",     "mean cost",        "median cost",    "best cost",
    "mean J/J_best", "feasible", "mean path length", "mean time (ms)", "p (Holm)"};

std::size_t index_of(const std::vector<std::string>& labels, const std::string& label) {
  return static_cast<std::size_t>(std::find(labels.begin(), labels.end(), label) - labels.begin());
}

// The records, checked to be this campaign's and put in its order (problem, pipeline, run), so
// that the page's tables and figures follow the campaign file whatever order the runs finished in.
std::vector<nlohmann::json> campaign_records(const Campaign& campaign, const std::string& file) {
  std::vector<std::string> problems, pipelines;
  for (const auto& p : campaign.problems) problems.push_back(p.label);
  for (const auto& p : campaign.pipelines) pipelines.push_back(p.label);
  std::vector<nlohmann::json> records = campaign::read_results(file);
  for (std::size_t i = 0; i < records.size(); ++i) {
    const auto& record = records[i];
    const auto where = file + ":" + std::to_string(i + 1);
    const auto of = record.value("campaign", nlohmann::json::object());
    const std::string name = of.is_object() ? of.value("name", "") : "";
    if (name != campaign.name)
      throw usage_error(where + ": a record of campaign '" + name + "', not of '" + campaign.name +
                        "'; give the campaign file its results were written by");
    const std::string hash = of.value("hash", "");
    if (hash != campaign.hash())
      throw usage_error(where + ": written by another version of campaign '" + campaign.name +
                        "' (hash " + hash + ", the file's is " + campaign.hash() +
                        "); run `columba bench` again to bring the results up to date");
  }
  auto key = [&](const nlohmann::json& r) {
    return std::tuple(index_of(problems, r.value("problem_label", "")),
                      index_of(pipelines, r.value("pipeline_label", "")), r.value("run", 0LL));
  };
  std::stable_sort(records.begin(), records.end(),
                   [&](const auto& a, const auto& b) { return key(a) < key(b); });
  return records;
}

std::string joined(const std::vector<std::string>& items) {
  std::string text;
  for (const auto& item : items) text += (text.empty() ? "" : ", ") + item;
  return text.empty() ? "unknown" : text;
}

std::string provenance_line(const ReportArguments& args, const Campaign& campaign,
                            const std::vector<nlohmann::json>& records) {
  const auto made = campaign::provenance_of(records);
  const std::size_t all = campaign.all_runs().size();
  const std::string runs = records.size() == all ? std::to_string(all) + " runs"
                                                 : std::to_string(records.size()) + " of " +
                                                       std::to_string(all) + " runs";
  std::ostringstream line;
  line << "Provenance: " << runs << " in `" << args.results << "`; commit " << joined(made.commits)
       << " (columba " << joined(made.columba_versions) << "); plugins " << joined(made.plugins)
       << "; machine " << campaign::machine_description() << "; command `" << args.bench_command()
       << "`; newest record " << campaign::modification_date(args.results) << ".";
  return line.str();
}

CampaignTable rows_of(const CampaignTable& table, const std::string& problem) {
  CampaignTable one = table;
  one.rows.clear();
  for (const auto& row : table.rows)
    if (row.problem == problem) one.rows.push_back(row);
  return one;
}

std::string markdown_table(const CampaignTable& table, const std::string& problem) {
  const campaign::TextTable full = campaign::long_layout(rows_of(table, problem));
  std::vector<std::string> columns;
  for (const auto& column : kPageColumns)
    if (std::find(full.header().begin(), full.header().end(), column) != full.header().end())
      columns.push_back(column);
  std::ostringstream text;
  full.with_columns(columns).without_empty_columns().print_markdown(text);
  return text.str();
}

// Where a pipeline's time goes: per pipeline of `problem` with more than one stage, each stage's
// solver and its median seconds over the runs (a stage a budget never reached counts no run).
// Empty when no pipeline there has stages to tell apart.
std::string stage_time_table(const std::vector<nlohmann::json>& records,
                             const std::string& problem) {
  std::vector<std::string> pipelines;
  std::map<std::string, std::vector<std::pair<std::string, std::vector<double>>>> stages;
  for (const auto& record : records) {
    if (record.value("problem_label", "") != problem || !record.contains("stages")) continue;
    const std::string pipeline = record.value("pipeline_label", "");
    if (!stages.contains(pipeline)) pipelines.push_back(pipeline);
    auto& columns = stages[pipeline];
    const nlohmann::json& list = record["stages"];
    for (std::size_t i = 0; i < list.size(); ++i) {
      if (columns.size() <= i) columns.push_back({list[i].value("solver", ""), {}});
      columns[i].second.push_back(list[i].value("seconds", 0.0));
    }
  }
  std::size_t widest = 0;
  for (const auto& [pipeline, columns] : stages) widest = std::max(widest, columns.size());
  if (widest < 2) return "";
  std::ostringstream text;
  text << "\nTime per stage (median seconds over the runs):\n\n| pipeline |";
  for (std::size_t i = 0; i < widest; ++i) text << " stage " << i + 1 << " |";
  text << "\n|---|";
  for (std::size_t i = 0; i < widest; ++i) text << "---|";
  text << '\n';
  for (const auto& pipeline : pipelines) {
    text << "| " << pipeline << " |";
    const auto& columns = stages[pipeline];
    for (std::size_t i = 0; i < widest; ++i) {
      if (i < columns.size())
        text << ' ' << columns[i].first << ' '
             << campaign::format_number(campaign::summarise(columns[i].second).median, 3) << " s";
      text << " |";
    }
    text << '\n';
  }
  return text.str();
}

// Draws every problem's figures into `folder` as PNG, leaving out the scripts, data and SVG
// (`columba plot` keeps them); the figure names per problem label.
std::map<std::string, std::vector<std::string>> draw_figures(
    const std::vector<nlohmann::json>& records, const fs::path& folder) {
  require_gnuplot();
  const PlotData data = collect_plot_data(records, {});
  fs::create_directories(folder);
  std::map<std::string, std::vector<std::string>> names;
  for (const auto& problem : data.problems) {
    names[problem.label] = plot_problem(data, problem, folder);
    for (const auto& name : names[problem.label]) fs::remove(folder / (name + ".svg"));
  }
  fs::remove_all(folder / "gnuplot");
  return names;
}

std::string figure_links(const std::vector<std::string>& names, const fs::path& folder,
                         const fs::path& page) {
  const fs::path base = fs::absolute(page).parent_path();
  std::string text;
  for (const auto& name : names) {
    const auto link = fs::relative(fs::absolute(folder) / (name + ".png"), base);
    text += "![" + name + "](" + link.generic_string() + ")\n";
  }
  return text;
}

std::string page_text(const ReportArguments& args, const Campaign& campaign,
                      const std::vector<nlohmann::json>& records, const CampaignTable& table,
                      const std::map<std::string, std::vector<std::string>>& figures) {
  std::ostringstream page;
  page << "# Results: " << campaign.name << "\n\n"
       << campaign.description << "\n\n"
       << provenance_line(args, campaign, records) << "\n\n"
       << "Costs are each run's best cost. p (Holm): two-sided Wilcoxon rank-sum test of the "
          "costs against the reference pipeline, "
       << table.reference
       << ", on the same problem, Holm-corrected over the page's comparisons; a difference is "
          "called significant below "
       << campaign::format_number(campaign::kSignificanceLevel, 3) << ".\n";
  for (const auto& problem : table.problems) {
    page << "\n## " << problem << "\n\n"
         << markdown_table(table, problem) << stage_time_table(records, problem);
    if (const auto it = figures.find(problem); it != figures.end())
      page << '\n' << figure_links(it->second, args.figure_folder(campaign), args.out);
  }
  page << "\n## What it says\n";
  for (const auto& problem : table.problems) {
    page << "\n**" << problem << ".**";
    for (const auto& sentence : campaign::findings(table, problem)) page << ' ' << sentence;
    page << '\n';
  }
  return page.str();
}

void report(const ReportArguments& args) {
  const Campaign campaign =
      campaign::campaign_from_json(read_json(args.campaign_file), args.campaign_file);
  if (campaign.description.empty())
    throw usage_error(args.campaign_file +
                      ": no \"description\"; a results page opens with one paragraph saying what "
                      "the campaign tests");
  const auto records = campaign_records(campaign, args.results);
  const CampaignTable table = campaign::build_table(
      records, args.reference.empty() ? campaign.pipelines.front().label : args.reference);
  std::map<std::string, std::vector<std::string>> figures;
  if (!args.no_figures) figures = draw_figures(records, args.figure_folder(campaign));
  if (const auto folder = fs::path(args.out).parent_path(); !folder.empty())
    fs::create_directories(folder);
  write_text(args.out, page_text(args, campaign, records, table, figures));
  std::cout << args.out << '\n';
}

}  // namespace

void add_report_command(CLI::App& app) {
  auto args = std::make_shared<ReportArguments>();
  auto* cmd = app.add_subcommand(
      "report",
      "Write a campaign's results page (Markdown): its description, one provenance line, a table "
      "and figures per problem, and what the statistics say");
  add_results_argument(*cmd, args->results);
  cmd->add_option("--campaign", args->campaign_file,
                  "The campaign file the results were written by (its \"description\" opens the "
                  "page)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", args->out, "The page to write, PAGE.md")->required();
  cmd->add_option("--figures", args->figures,
                  "Folder for the page's figures (PNG; default: figures/NAME beside the page)");
  cmd->add_flag("--no-figures", args->no_figures, "Write the page without figures (no gnuplot)");
  cmd->add_option("--reference", args->reference,
                  "Pipeline label the others are tested against (default: the campaign's first)");
  cmd->add_option("--command", args->command,
                  "The command that made the results, for the provenance line (default: the "
                  "`columba bench` that writes RESULTS)");
  cmd->callback([args] { report(*args); });
}

}  // namespace columba::cli
