// `columba run`: one problem, one solver or pipeline, one seed.

#include <charconv>
#include <fstream>
#include <iostream>
#include <optional>

#include "cli_support.hpp"
#include "columba/campaign/text_table.hpp"
#include "columba/error.hpp"
#include "columba/pipeline.hpp"
#include "columba/record.hpp"
#include "columba/thread_pool.hpp"
#include "commands.hpp"
#include "mission_arguments.hpp"
#include "path_output.hpp"

namespace columba::cli {

using campaign::format_number;
using campaign::TextTable;

namespace {

struct RunArguments {
  ProblemArguments problem;
  std::string solver;
  std::string pipeline_file;
  std::vector<std::string> solver_options;
  std::string seed = "1";
  std::optional<std::int64_t> budget_evaluations;
  std::optional<std::int64_t> budget_iterations;
  std::optional<double> budget_seconds;
  std::optional<double> target;
  int threads = 0;
  bool time_cost = false;
  std::string json_file;
  std::string trace_file;
  std::string path_file;
  std::string mission_file;
  const CLI::Option* mission_option = nullptr;  // --mission-out, to tell '' from not given
  MissionArguments mission;

  // CLI11 reads unsigned integers with strtoull, which wraps "-1" and saturates overflow; a
  // record must never name a seed the user did not give.
  std::uint64_t seed_value() const {
    std::uint64_t value = 0;
    const auto [end, error] = std::from_chars(seed.data(), seed.data() + seed.size(), value);
    if (seed.empty() || error != std::errc() || end != seed.data() + seed.size())
      throw usage_error("--seed: '" + seed + "' is not an integer in [0, 18446744073709551615]");
    return value;
  }

  Budget budget() const { return {budget_evaluations, budget_iterations, budget_seconds, target}; }

  PipelineSpec pipeline() const {
    if (solver.empty() == pipeline_file.empty())
      throw usage_error("give exactly one of --solver NAME|\"A -> B\" and --pipeline FILE.json");
    PipelineSpec spec = solver.empty() ? pipeline_from_json(read_json(pipeline_file), pipeline_file)
                                       : parse_pipeline(solver);
    apply_stage_options(spec, parse_key_values(solver_options, "--solver-opt"));
    return spec;
  }
};

void print_summary(const Problem& problem, const RunDescription& run, const PipelineResult& out,
                   const nlohmann::json& report) {
  const Result& r = out.result;
  TextTable summary({"", ""});
  summary.add_row({"problem", problem.extra_info()});
  summary.add_row({"solver", run.pipeline.text()});
  for (std::size_t k = 0; k < out.stages.size(); ++k)
    summary.add_row({out.stages.size() == 1 ? "settings" : "settings " + std::to_string(k + 1),
                     out.stages[k].summary});
  summary.add_row({"seed", std::to_string(run.seed)});
  summary.add_row({"best cost", format_number(r.best_cost, 12)});
  if (const auto best = problem.best_known_cost(); best && *best != 0.0)
    summary.add_row({"J / J_best", format_number(r.best_cost / *best, 6)});
  summary.add_row({"evaluations", std::to_string(r.evaluations)});
  summary.add_row({"iterations", std::to_string(r.iterations)});
  summary.add_row({"time", format_number(r.seconds, 4) + " s"});
  if (r.cost_seconds && r.seconds > 0)
    summary.add_row({"cost time", format_number(*r.cost_seconds, 4) + " s (" +
                                      format_number(100 * (1 - *r.cost_seconds / r.seconds), 3) +
                                      " % of the run outside the cost)"});
  summary.add_row({"stop reason", to_string(r.stop_reason)});
  if (report.is_object())
    for (const auto& [key, value] : report.items())
      if (key != "cost" && (value.is_primitive()))
        summary.add_row(
            {key, value.is_number_float() ? format_number(value.get<double>(), 10) : value.dump()});
  summary.print(std::cout, /*with_header=*/false);
  if (out.stages.size() < 2) return;
  std::cout << '\n';
  TextTable stages(
      {"stage", "solver", "cost in", "cost out", "evaluations", "time (s)", "stop reason"});
  for (std::size_t k = 0; k < out.stages.size(); ++k) {
    const StageResult& s = out.stages[k];
    if (!s.not_run.empty()) {
      stages.add_row({std::to_string(k + 1), s.solver, format_number(s.cost_in, 10), "-", "0", "-",
                      "not run: " + s.not_run});
      continue;
    }
    stages.add_row({std::to_string(k + 1), s.solver, format_number(s.cost_in, 10),
                    format_number(s.cost_out, 10), std::to_string(s.evaluations),
                    format_number(s.seconds, 4), to_string(s.stop_reason)});
  }
  stages.print(std::cout);
}

void run(const RunArguments& args) {
  const Registry registry = open_registry();
  args.mission.require_target(*args.mission_option, args.mission_file);
  const auto problem = args.problem.make(registry);
  if (!args.mission_file.empty()) args.mission.check(args.mission_file);
  RunDescription description{args.problem.name, args.problem.option_json(),
                             args.pipeline(),   args.seed_value(),
                             args.budget(),     0};
  ThreadPool pool(args.threads);
  description.threads = pool.size();
  RunSettings settings{description.seed, description.budget, &pool, {}, args.time_cost};
  const PipelineResult out = run_pipeline(registry, *problem, description.pipeline, settings);
  for (std::size_t k = 0; k < out.stages.size(); ++k)
    if (!out.stages[k].not_run.empty())
      std::cerr << "columba: warning: stage " << k + 1 << " (" << out.stages[k].solver
                << ") did not run: " << out.stages[k].not_run << '\n';
  const nlohmann::json record = make_run_record(registry, *problem, description, out);
  print_summary(*problem, description, out, record["report"]);
  if (!args.json_file.empty()) write_text(args.json_file, record.dump(2) + "\n");
  if (!args.trace_file.empty()) write_trace_csv(out.result.trace, args.trace_file);
  if (!args.path_file.empty()) write_path_csv(record["report"], problem->name(), args.path_file);
  if (!args.mission_file.empty())
    args.mission.write_to(record["report"], "problem '" + problem->name() + "'", args.mission_file);
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto args = std::make_shared<RunArguments>();
  auto* cmd = app.add_subcommand("run", "Run a solver or a pipeline on a problem");
  args->problem.add_to(*cmd);
  cmd->add_option("--solver", args->solver,
                  "Solver, or a pipeline \"aoqpio -> nlopt:LN_BOBYQA -> ceres:lm\"; a stage may "
                  "carry its own budget and start count: \"lattice[seconds=0.3] -> "
                  "nlopt:LD_SLSQP[evaluations=5000,starts=4]\" (keys evaluations, iterations, "
                  "seconds, target, starts)");
  cmd->add_option("--pipeline", args->pipeline_file,
                  "Pipeline JSON file with per-stage options and budgets")
      ->check(CLI::ExistingFile);
  cmd->add_option("--solver-opt", args->solver_options,
                  "Solver option KEY=VALUE (repeatable); in a pipeline STAGE.KEY=VALUE, STAGE a "
                  "1-based index or a solver name");
  cmd->add_option("--seed", args->seed, "Seed of the run's random engine")->capture_default_str();
  cmd->add_option("--budget-evals", args->budget_evaluations,
                  "Stop after N evaluations (the pipeline's total)")
      ->check(integer_at_least(1));
  cmd->add_option("--budget-iters", args->budget_iterations, "Stop each stage after N iterations")
      ->check(integer_at_least(1));
  cmd->add_option("--budget-seconds", args->budget_seconds,
                  "Stop after T seconds of wall time (the pipeline's total). A stage without "
                  "seconds of its own gets an equal share of the time left among itself and the "
                  "later stages without theirs, after those stages' own seconds; what it leaves "
                  "unused carries on to the next stage")
      ->check(positive_finite());
  cmd->add_option("--target", args->target, "Stop once a cost <= F is found")->check(finite());
  cmd->add_option("--threads", args->threads, "Evaluation threads (0: all cores)")
      ->check(thread_count_check())
      ->capture_default_str();
  cmd->add_flag("--time-cost", args->time_cost,
                "Time the problem's own work: the record's cost_seconds and the share of the run "
                "outside the cost (two clock reads per call into the problem)");
  cmd->add_option("--json", args->json_file, "Write the whole result as JSON");
  cmd->add_option("--trace", args->trace_file, "Write the convergence trace as CSV");
  cmd->add_option("--path-out", args->path_file,
                  "Write the best path's vertices as CSV x,y,z (path problems)");
  args->mission_option =
      cmd->add_option("--mission-out", args->mission_file,
                      "Write the best path as a mission file: .plan, .waypoints, .kml, .geojson, "
                      ".gpx (needs a problem placed on the Earth: a scenario with \"geo\")");
  args->mission.add_to(*cmd);
  cmd->callback([args] { run(*args); });
}

}  // namespace columba::cli
