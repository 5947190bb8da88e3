// `columba evaluate`: the report of one point, given as the decision vector or as a path.

#include <charconv>
#include <cmath>
#include <iostream>
#include <sstream>

#include "cli_support.hpp"
#include "columba/error.hpp"
#include "columba/record.hpp"
#include "commands.hpp"
#include "path_output.hpp"

namespace columba::cli {

namespace {

struct EvaluateArguments {
  ProblemArguments problem;
  std::string x_file;
  std::string waypoints_file;
};

Vector read_decision_vector(const std::filesystem::path& file) {
  std::istringstream text(read_text(file));
  std::vector<double> values;
  std::string token;
  while (text >> token) {
    double v = 0.0;
    const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), v);
    if (error != std::errc() || end != token.data() + token.size())
      throw usage_error(file.string() + ": '" + token + "' is not a number (entry " +
                        std::to_string(values.size() + 1) + ")");
    if (!std::isfinite(v))
      throw usage_error(file.string() + ": '" + token + "' is not a finite number (entry " +
                        std::to_string(values.size() + 1) + ")");
    values.push_back(v);
  }
  return Eigen::Map<const Vector>(values.data(), static_cast<Eigen::Index>(values.size()));
}

Vector point_of(const EvaluateArguments& args, const Problem& problem) {
  if (args.x_file.empty() == args.waypoints_file.empty())
    throw usage_error("give exactly one of --x FILE and --waypoints FILE.csv");
  if (!args.waypoints_file.empty()) {
    if (!problem.can_import())
      throw usage_error("problem '" + problem.name() + "' does not take --waypoints; use --x");
    return problem.import_point({{"waypoints", read_points_csv(args.waypoints_file)}});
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
                  "CSV of x,y,z waypoints in world coordinates (start and goal excluded)")
      ->check(CLI::ExistingFile);
  cmd->callback([args] { evaluate(*args); });
}

}  // namespace columba::cli
