// `columba evaluate`: the report of one point, given as the decision vector or as a path.

#include <filesystem>
#include <iostream>

#include "cli_support.hpp"
#include "columba/error.hpp"
#include "columba/mission/fleet.hpp"
#include "columba/mission/loader.hpp"
#include "columba/record.hpp"
#include "commands.hpp"
#include "decision_vector.hpp"
#include "path_output.hpp"

namespace columba::cli {

namespace {

struct EvaluateArguments {
  ProblemArguments problem;
  std::string x_file;
  std::string waypoints_file;
  std::string mission_file;
  std::string mission_format;
  mission::ImportSettings import;
  const CLI::Option* format_option = nullptr;  // --format, which needs --mission
};

// A fleet (its report has "vehicles") reads every vehicle's path: from FILE-NAME.EXT for each
// vehicle NAME (.plan, .waypoints), so FILE itself need not exist, or from FILE.
Vector mission_point(const EvaluateArguments& args, const Problem& problem) {
  args.import.validate();
  const auto format = args.mission_format.empty()
                          ? mission::format_of(args.mission_file)
                          : mission::parse_format(args.mission_format, "--format");
  const Vector centre = (problem.bounds().lower + problem.bounds().upper) / 2;
  const bool fleet = mission::is_fleet_report(problem.report(centre));
  if ((!fleet || mission::holds_fleet(format)) &&
      !std::filesystem::is_regular_file(args.mission_file))
    throw usage_error("--mission: File does not exist: " + args.mission_file);
  if (fleet)
    return mission::import_fleet_mission_file(problem, args.mission_file, format, args.import);
  return mission::import_mission_file(problem, args.mission_file, format, args.import);
}

Vector point_of(const EvaluateArguments& args, const Problem& problem) {
  const int given =
      !args.x_file.empty() + !args.waypoints_file.empty() + !args.mission_file.empty();
  if (given != 1)
    throw usage_error("give exactly one of --x FILE and --waypoints FILE.csv (or --mission FILE)");
  if (args.mission_file.empty() && args.format_option->count() > 0)
    throw usage_error("--format says what --mission holds, but no --mission is given");
  if (!args.mission_file.empty()) return mission_point(args, problem);
  if (!args.waypoints_file.empty()) {
    if (!problem.can_import())
      throw usage_error("problem '" + problem.name() + "' does not take --waypoints; use --x");
    const auto points = read_points_csv(args.waypoints_file);
    return problem.import_point(
        {{"waypoints", waypoints_for_import(points, problem, args.waypoints_file)}});
  }
  Vector x = read_decision_vector(args.x_file);
  if (x.size() != problem.dimension())
    throw usage_error(args.x_file + ": " + std::to_string(x.size()) + " values, but problem '" +
                      problem.name() + "' has dimension " + std::to_string(problem.dimension()));
  return x;
}

void evaluate(const EvaluateArguments& args) {
  const Registry registry = open_registry();
  const auto problem = args.problem.make(registry);
  const Vector x = point_of(args, *problem);
  nlohmann::json report = problem->report(x);
  report["in_bounds"] = problem->bounds().contains(x);
  if (const auto best = problem->best_known_cost()) report["best_known_cost"] = *best;
  std::cout << report.dump(2) << '\n';
}

}  // namespace

void add_evaluate_command(CLI::App& app) {
  auto args = std::make_shared<EvaluateArguments>();
  auto* cmd = app.add_subcommand("evaluate", "Report the cost and metrics of one point or path");
  args->problem.add_to(*cmd);
  cmd->add_option("--x", args->x_file, "File of the decision values, whitespace-separated")
      ->check(CLI::ExistingFile);
  cmd->add_option("--waypoints", args->waypoints_file,
                  "CSV of x,y,z waypoints in world coordinates: the problem's W waypoints, or "
                  "W + 2 points with its start first and its goal last (as run --path-out "
                  "writes them)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--mission", args->mission_file,
                  "Mission file (.plan, .waypoints, .kml, .geojson, .gpx) to score: its first and "
                  "last vertex must be the problem's start and goal; for a fleet, the FILE that "
                  "run --mission-out was given (each vehicle's FILE-NAME.plan or .waypoints, or "
                  "every vehicle in FILE.kml, .geojson, .gpx)");
  args->format_option = cmd->add_option(
      "--format", args->mission_format,
      "Format of --mission: plan, wpl, kml, geojson, gpx (default: from the extension)");
  cmd->add_flag("--resample", args->import.resample,
                "When the mission's waypoint count is not the problem's W, lay W waypoints at "
                "equal arc length along it (default: refuse)");
  cmd->add_option("--endpoint-tolerance", args->import.endpoint_tolerance_m,
                  "How far (m, [0, 1e7]) the mission's first and last vertex may be from start "
                  "and goal")
      ->capture_default_str();
  cmd->callback([args] { evaluate(*args); });
}

}  // namespace columba::cli
