// `columba plot DIR/results.jsonl`: the campaign's figures (gnuplot, PNG and SVG).

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>

#include "cli_support.hpp"
#include "columba/campaign/report_keys.hpp"
#include "columba/campaign/results.hpp"
#include "columba/error.hpp"
#include "commands.hpp"
#include "plot/data.hpp"
#include "plot/figures.hpp"
#include "plot/gnuplot.hpp"

namespace columba::cli {

namespace {

namespace fs = std::filesystem;

struct PlotArguments {
  std::string results;
  std::string out;
  std::vector<std::string> worlds;  // LABEL=FILE

  fs::path folder() const {
    if (!out.empty()) return out;
    const fs::path input(results);
    return (fs::is_directory(input) ? input : input.parent_path()) / "figures";
  }
};

// The campaign's records, or a run's one record (`run --json`) labelled as a campaign labels
// its runs: the problem and the solver.
std::vector<nlohmann::json> plot_records(const std::string& input) {
  std::vector<nlohmann::json> records = read_run_records(input);
  if (records.size() != 1 || !records.front().is_object()) return records;
  nlohmann::json& record = records.front();
  for (const auto& [label, name] :
       {std::pair{"problem_label", "problem"}, std::pair{"pipeline_label", "solver"}})
    if (!record.contains(label) && record.contains(name) && record[name].is_string())
      record[label] = record[name];
  if (!record.contains("run")) record["run"] = 0;
  return records;
}

std::map<std::string, World> read_worlds(const std::vector<std::string>& arguments) {
  std::map<std::string, World> worlds;
  for (const auto& argument : arguments) {
    const auto equals = argument.find('=');
    if (equals == std::string::npos || equals == 0 || equals + 1 == argument.size())
      throw usage_error("--world " + argument +
                        ": expected LABEL=FILE.json (a problem label of the results)");
    const std::string file = argument.substr(equals + 1);
    const nlohmann::json json = read_json(file);
    // A whole report (saved from `columba evaluate`) or its "world" object.
    const bool report = json.is_object() && json.contains(campaign::report_keys::world);
    worlds[argument.substr(0, equals)] =
        world_from_json(report ? json[campaign::report_keys::world] : json, file);
  }
  return worlds;
}

void check_labels(const PlotData& data, const std::map<std::string, World>& worlds) {
  for (const auto& [label, world] : worlds) {
    bool known = false;
    std::string labels;
    for (const auto& problem : data.problems) {
      known = known || problem.label == label;
      labels += (labels.empty() ? "" : ", ") + problem.label;
    }
    if (!known)
      throw usage_error("--world " + label + "=...: no problem label '" + label +
                        "' in the results; known: " + labels);
  }
}

// Whether a convergence curve of the problem has a finite point: runs that all ended at +inf
// (null costs) leave gnuplot an empty range.
void plot(const PlotArguments& args) {
  require_gnuplot();
  const auto worlds = read_worlds(args.worlds);
  const PlotData data = collect_plot_data(plot_records(args.results), worlds);
  check_labels(data, worlds);
  const bool any_finite = std::any_of(data.problems.begin(), data.problems.end(), has_finite_cost);
  if (!any_finite)
    throw usage_error(args.results + ": nothing to plot: no run found a finite cost (every " +
                      "\"best_cost\" and trace cost is null)");
  const fs::path folder = args.folder();
  fs::create_directories(folder);
  for (const auto& problem : data.problems)
    for (const auto& name : plot_problem(data, problem, folder))
      std::cout << (folder / name).string() << ".png  " << (folder / name).string() << ".svg\n";
}

}  // namespace

void add_plot_command(CLI::App& app) {
  auto args = std::make_shared<PlotArguments>();
  auto* cmd = app.add_subcommand(
      "plot",
      "Figures of a campaign or a run (gnuplot, PNG and SVG): convergence per problem; for path "
      "problems the best paths from above and in 3-D, and their altitude profiles; for fleets "
      "every vehicle's path of each best run, and the closest pair of vehicles over time");
  cmd->add_option("results", args->results,
                  "A campaign's results: DIR/results.jsonl written by `columba bench`, or DIR; "
                  "or a run's record (run --json)")
      ->required()
      ->check(CLI::ExistingPath);
  cmd->add_option("--out", args->out,
                  "Folder for the figures, scripts and data (default: DIR/figures)");
  cmd->add_option("--world", args->worlds,
                  "LABEL=FILE.json: terrain and threats to draw under problem LABEL's paths when "
                  "its reports carry no \"world\": a report saved from `columba evaluate`, or its "
                  "\"world\" object (docs/plugins.md, report keys; repeatable)");
  cmd->callback([args] { plot(*args); });
}

}  // namespace columba::cli
