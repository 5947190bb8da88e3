// `columba export`: the best path of a run record (`run --json`) or of a campaign's results as
// mission files a ground station loads (mission/formats.hpp).

#include <cmath>
#include <iostream>
#include <map>

#include "cli_support.hpp"
#include "columba/campaign/results.hpp"
#include "columba/error.hpp"
#include "columba/mission/fleet.hpp"
#include "commands.hpp"
#include "mission_arguments.hpp"

namespace columba::cli {

namespace {

struct ExportArguments {
  std::string input;
  std::string out;
  const CLI::Option* out_option = nullptr;
  bool best_per_pipeline = false;
  MissionArguments mission;
};

std::string text_of(const nlohmann::json& record, const char* key, const char* fallback) {
  if (record.contains(key) && record[key].is_string()) return record[key].get<std::string>();
  return record.value(fallback, std::string("unknown"));
}

// Letters, digits, '.', '-' and '_' kept; anything else (spaces, "->", ':') becomes '_'.
std::string file_stem(const std::string& text) {
  std::string stem;
  for (const char c : text)
    stem +=
        std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_' ? c : '_';
  return stem;
}

// The report of a run record, which must be an object (as run --json writes it) with one.
const nlohmann::json& report_of(const nlohmann::json& record, const std::string& where) {
  if (!record.is_object())
    throw usage_error(where + ": not a run record (a JSON object, as run --json writes; got " +
                      std::string(record.type_name()) + ")");
  if (!record.contains("report") || !record["report"].is_object())
    throw usage_error(where + ": the run record has no \"report\" object, so no path");
  return record["report"];
}

// A path, or a fleet's paths (a "vehicles" array).
bool has_path(const nlohmann::json& record) {
  if (!record.is_object() || !record.contains("report")) return false;
  const nlohmann::json& report = record["report"];
  return mission::is_fleet_report(report) ||
         (report.is_object() && report.contains("start") && report.contains("waypoints") &&
          report.contains("goal"));
}

bool better(const nlohmann::json& a, const nlohmann::json* b) {
  if (!a.contains("best_cost") || !a["best_cost"].is_number() || !has_path(a)) return false;
  return b == nullptr || a["best_cost"].get<double>() < (*b)["best_cost"].get<double>();
}

// Pairs whose runs hold no path are said on stderr; none at all is an error.
void say_pathless(const ExportArguments& args,
                  const std::map<std::pair<std::string, std::string>, const nlohmann::json*>& best,
                  std::size_t runs) {
  std::size_t exported = 0;
  for (const auto& entry : best) {
    if (entry.second != nullptr) {
      ++exported;
      continue;
    }
    std::cerr << "columba: warning: " << args.input << ": no run of " << entry.first.first << " / "
              << entry.first.second << " has a path and a cost; nothing exported for it\n";
  }
  if (exported == 0)
    throw usage_error(args.input + ": none of its " + std::to_string(runs) +
                      " runs has a path (a report with \"start\", \"waypoints\" and \"goal\") "
                      "and a cost, so there is no mission to export");
}

// The lowest-cost run of each (problem, pipeline), one set of files each in the folder --out.
void export_best(const ExportArguments& args, const std::vector<nlohmann::json>& records) {
  std::map<std::pair<std::string, std::string>, const nlohmann::json*> best;
  for (const auto& r : records) {
    const auto key = std::make_pair(text_of(r, "problem_label", "problem"),
                                    text_of(r, "pipeline_label", "solver"));
    auto [at, fresh] = best.try_emplace(key, nullptr);
    if (better(r, at->second)) at->second = &r;
  }
  say_pathless(args, best, records.size());
  const std::filesystem::path dir = args.out;
  MissionArguments mission = args.mission;
  if (mission.format.empty()) mission.format = "all";
  mission.check(dir);
  create_folder(dir);
  for (const auto& [key, record] : best) {
    if (record == nullptr) continue;
    const std::string stem = file_stem(key.first + "__" + key.second);
    const std::string where = args.input + ": " + key.first + " / " + key.second + " (run " +
                              record->value("run", nlohmann::json(0)).dump() + ")";
    for (const auto f : mission.formats_for(dir))
      mission.write((*record)["report"], where, f, dir / (stem + mission::extension(f)));
  }
}

void run_export(const ExportArguments& args) {
  args.mission.require_target(*args.out_option, args.out);
  const std::vector<nlohmann::json> records = read_run_records(args.input);
  if (args.best_per_pipeline) return export_best(args, records);
  if (records.size() != 1)
    throw usage_error(args.input + " holds " + std::to_string(records.size()) +
                      " runs; give --best-per-pipeline to export the best of each pipeline");
  args.mission.write_to(report_of(records.front(), args.input), args.input, args.out);
}

}  // namespace

void add_export_command(CLI::App& app) {
  auto args = std::make_shared<ExportArguments>();
  auto* cmd = app.add_subcommand(
      "export",
      "Write a result's best path as a mission: QGC .plan, .waypoints, KML, GeoJSON, GPX");
  cmd->add_option("result", args->input,
                  "A run's JSON (run --json), or a campaign's results.jsonl or folder")
      ->required()
      ->check(CLI::ExistingPath);
  args->out_option =
      cmd->add_option("--out", args->out,
                      "Mission file (format from its extension), or a folder with --format all or "
                      "--best-per-pipeline")
          ->required();
  cmd->add_flag("--best-per-pipeline", args->best_per_pipeline,
                "Export the lowest-cost run of each problem and pipeline into the folder --out, "
                "as PROBLEM__PIPELINE.EXT (every format unless --format)");
  args->mission.add_to(*cmd);
  cmd->callback([args] { run_export(*args); });
}

}  // namespace columba::cli
