// `columba run` end to end: the issue's acceptance run, the JSON record, reproducibility for a
// seed and across thread counts, the trace CSV, budgets and pipelines from the command line.

#include "cli_test_support.hpp"

namespace columba {
namespace {

using test::columba;
using test::shell_quoted;
using ::testing::HasSubstr;

const std::string kAcceptance =
    "run --problem sphere --problem-opt dim=30 --solver pso --seed 1 --budget-evals 200000";

struct RunOutput {
  test::CommandResult command;
  nlohmann::json record;
};

// Runs `columba run ARGUMENTS --json FILE` and reads the record back.
RunOutput run_json(const std::string& arguments, const std::string& name,
                   const std::vector<std::string>& plugin_cases = {}) {
  const test::TempDir dir("cli_run_" + name);
  const auto file = dir / "run.json";
  RunOutput run{columba(arguments + " --json " + shell_quoted(file.string()), plugin_cases), {}};
  EXPECT_EQ(run.command.exit_code, 0) << run.command.err;
  if (run.command.exit_code == 0) run.record = nlohmann::json::parse(test::read_file(file));
  return run;
}

nlohmann::json without_times(nlohmann::json record) {
  record.erase("seconds");
  for (auto& stage : record["stages"]) stage.erase("seconds");
  return record;
}

std::string without_time_line(const std::string& text) {
  std::string kept;
  for (const auto& line : test::lines_of(text))
    if (line.rfind("time ", 0) != 0) kept += line + "\n";
  return kept;
}

TEST(CliRun, AcceptanceSphere30WithPsoReachesBelow1e8) {
  const RunOutput run = run_json(kAcceptance, "acceptance");
  ASSERT_FALSE(run.record.is_null());
  EXPECT_LT(run.record["best_cost"].get<double>(), 1e-8);
  EXPECT_LE(run.record["evaluations"].get<std::int64_t>(), 200000);
  EXPECT_EQ(run.record["best_x"].size(), 30u);
  for (const char* row : {"best cost", "evaluations", "iterations", "time", "stop reason"})
    EXPECT_NE(test::row_of(run.command.out, row), "") << row;
}

TEST(CliRun, TimeCostRecordsTheSecondsInTheCostAndPrintsTheShareOutside) {
  const std::string line =
      "run --problem rastrigin --problem-opt dim=5 --solver pso --seed 4 "
      "--solver-opt population=20 --solver-opt iterations=10 --threads 1";
  const RunOutput timed = run_json(line + " --time-cost", "time_cost");
  ASSERT_TRUE(timed.record.contains("cost_seconds"));
  const double cost = timed.record["cost_seconds"].get<double>();
  EXPECT_GT(cost, 0.0);
  EXPECT_LE(cost, timed.record["seconds"].get<double>());
  EXPECT_EQ(timed.record["stages"][0]["cost_seconds"].get<double>(), cost);
  EXPECT_THAT(test::row_of(timed.command.out, "cost time"), HasSubstr("outside the cost"));
  const RunOutput plain = run_json(line, "no_time_cost");
  EXPECT_FALSE(plain.record.contains("cost_seconds"));
  EXPECT_EQ(test::row_of(plain.command.out, "cost time"), "");
  nlohmann::json stripped = timed.record;
  stripped.erase("cost_seconds");
  stripped["stages"][0].erase("cost_seconds");
  EXPECT_EQ(without_times(stripped)["best_x"], without_times(plain.record)["best_x"]);
}

TEST(CliRun, TheJsonRecordHasEveryStableKey) {
  const RunOutput run = run_json(
      "run --problem rastrigin --problem-opt dim=5 --solver pso --seed 4 "
      "--solver-opt population=20 --solver-opt iterations=10",
      "keys");
  const nlohmann::json& r = run.record;
  for (const char* key : {"best_cost", "best_x", "evaluations", "iterations", "seconds",
                          "stop_reason", "seed", "trace", "options", "plugins", "commit"})
    EXPECT_TRUE(r.contains(key)) << key;
  EXPECT_EQ(r["seed"], 4);
  EXPECT_EQ(r["evaluations"], 20 * 11);
  EXPECT_EQ(r["iterations"], 10);
  EXPECT_EQ(r["stop_reason"], "finished");
  EXPECT_EQ(r["trace"].size(), 10u);
  EXPECT_EQ(r["options"]["problem"]["dim"], 5);
  EXPECT_EQ(r["options"]["solver"][0]["population"], 20);
  EXPECT_EQ(r["options"]["solver"][0]["w"], 0.7298);  // defaults are recorded too
  EXPECT_FALSE(r["commit"].get<std::string>().empty());
  std::vector<std::string> plugins;
  for (const auto& p : r["plugins"]) {
    plugins.push_back(p["name"]);
    EXPECT_FALSE(p["version"].get<std::string>().empty());
  }
  EXPECT_EQ(plugins, (std::vector<std::string>{"rastrigin", "pso"}));
}

TEST(CliRun, SameSeedGivesIdenticalOutputApartFromTimes) {
  const RunOutput a = run_json(kAcceptance, "same_a");
  const RunOutput b = run_json(kAcceptance, "same_b");
  EXPECT_EQ(without_times(a.record).dump(), without_times(b.record).dump());
  EXPECT_EQ(without_time_line(a.command.out), without_time_line(b.command.out));
}

TEST(CliRun, AnotherSeedGivesAnotherRun) {
  const std::string base =
      "run --problem sphere --problem-opt dim=30 --solver pso --budget-evals 3000 ";
  const RunOutput a = run_json(base + "--seed 1", "seed_1");
  const RunOutput other = run_json(base + "--seed 2", "seed_2");
  EXPECT_NE(other.record["best_x"], a.record["best_x"]);
}

TEST(CliRun, OneAndTwoThreadsGiveTheSameBestPoint) {
  const RunOutput one = run_json(kAcceptance + " --threads 1", "threads_1");
  const RunOutput two = run_json(kAcceptance + " --threads 2", "threads_2");
  EXPECT_EQ(one.record["threads"], 1);
  EXPECT_EQ(two.record["threads"], 2);
  EXPECT_EQ(one.record["best_x"], two.record["best_x"]);
  EXPECT_EQ(one.record["best_cost"], two.record["best_cost"]);
  EXPECT_EQ(one.record["trace"], two.record["trace"]);
}

TEST(CliRun, TraceCsvHasAHeaderAndOneRowPerIteration) {
  const test::TempDir dir("cli_trace");
  const auto trace = dir / "trace.csv";
  const auto r = columba(
      "run --problem ackley --problem-opt dim=4 --solver pso --seed 3 "
      "--solver-opt population=10 --solver-opt iterations=7 --trace " +
      shell_quoted(trace.string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto lines = test::lines_of(test::read_file(trace));
  ASSERT_EQ(lines.size(), 8u);
  EXPECT_EQ(lines[0], "iteration,evaluations,best_cost,population,phase");
  EXPECT_THAT(lines[1], ::testing::MatchesRegex("1,20,[-+.0-9e]+,10,"));
  EXPECT_THAT(lines[7], ::testing::StartsWith("7,80,"));
}

TEST(CliRun, EachBudgetFlagStopsTheRunWithItsReason) {
  const std::string base =
      "run --problem sphere --problem-opt dim=10 --solver pso --seed 5 "
      "--solver-opt iterations=100000 ";
  const RunOutput evals = run_json(base + "--budget-evals 1000", "budget_evals");
  EXPECT_EQ(evals.record["stop_reason"], "evaluations");
  EXPECT_EQ(evals.record["evaluations"], 1000);
  const RunOutput iters = run_json(base + "--budget-iters 3", "budget_iters");
  EXPECT_EQ(iters.record["stop_reason"], "iterations");
  EXPECT_EQ(iters.record["iterations"], 3);
  const RunOutput target = run_json(base + "--target 5", "budget_target");
  EXPECT_EQ(target.record["stop_reason"], "target");
  EXPECT_LE(target.record["best_cost"].get<double>(), 5.0);
  const RunOutput seconds = run_json(base + "--budget-seconds 0.2", "budget_seconds");
  EXPECT_EQ(seconds.record["stop_reason"], "seconds");
  EXPECT_GE(seconds.record["seconds"].get<double>(), 0.2);
  EXPECT_LT(seconds.record["seconds"].get<double>(), 1.5);
}

TEST(CliRun, APipelineWithStageOptionsFromTheCommandLine) {
  const RunOutput run = run_json(
      "run --problem sphere --problem-opt dim=3 --seed 2 --solver "
      "'pso -> random_search' --solver-opt 1.population=8 "
      "--solver-opt 1.iterations=4 --solver-opt random_search.batch=3 "
      "--solver-opt 2.iterations=2",
      "pipeline_flags", {"probes"});
  const nlohmann::json& stages = run.record["stages"];
  ASSERT_EQ(stages.size(), 2u);
  EXPECT_EQ(stages[0]["evaluations"], 8 * 5);
  EXPECT_EQ(stages[1]["evaluations"], 1 + 3 * 2);
  EXPECT_EQ(run.record["evaluations"], 47);
  EXPECT_EQ(run.record["solver"], "pso -> random_search");
  EXPECT_LE(run.record["best_cost"].get<double>(), stages[0]["cost_out"].get<double>());
  EXPECT_THAT(run.command.out, HasSubstr("cost in"));  // the per-stage table
}

TEST(CliRun, APipelineFileWithPerStageOptionsAndBudgets) {
  const test::TempDir dir("cli_pipeline_file");
  test::write_file(dir / "p.json", R"({
  "stages": [
    {"solver": "random_search", "options": {"batch": 4}, "budget": {"evaluations": 10}},
    {"solver": "far_corner"}
  ],
  "budget": {"evaluations": 100}
})");
  const RunOutput run = run_json("run --problem sphere --problem-opt dim=2 --seed 1 --pipeline " +
                                     shell_quoted((dir / "p.json").string()),
                                 "pipeline_file", {"probes"});
  const nlohmann::json& stages = run.record["stages"];
  ASSERT_EQ(stages.size(), 2u);
  EXPECT_EQ(stages[0]["evaluations"], 10);
  EXPECT_EQ(stages[0]["stop_reason"], "evaluations");
  EXPECT_EQ(stages[1]["solver"], "far_corner");
  EXPECT_EQ(run.record["best_cost"], stages[0]["cost_out"]);  // the worse corner is not kept
  EXPECT_EQ(run.record["options"]["pipeline_budget"]["evaluations"], 100);
}

TEST(CliRun, AnInfiniteCostDeclaredLegitimateIsNoError) {
  const auto r = columba(
      "run --problem inf_cost --problem-opt from=0.5 --problem-opt "
      "declared=true --solver pso --seed 1 --solver-opt population=10 "
      "--solver-opt iterations=5",
      {"faulty"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

}  // namespace
}  // namespace columba
