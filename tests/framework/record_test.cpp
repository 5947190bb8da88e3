// Run records: the stable top-level keys, values that agree with the run, byte-identical records
// for the same seed apart from times, exact round trips of points, traces and stop reasons.

#include "columba/record.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "columba/version.hpp"
#include "framework_test_support.hpp"
#include "test_support.hpp"

namespace columba {
namespace {

using ::testing::HasSubstr;

const Registry& registry() { return test::registry_with_probes(); }

struct Recorded {
  nlohmann::json record;
  PipelineResult out;
};

Recorded record_of(std::uint64_t seed, ThreadPool* pool = nullptr, bool time_cost = false) {
  RunDescription run;
  run.problem = "rastrigin";
  run.problem_options = {{"dim", "4"}};
  run.pipeline = parse_pipeline("pso -> random_search");
  run.pipeline.stages[0].options = {{"population", "12"}, {"iterations", 5}};
  run.pipeline.stages[1].options = {{"batch", 3}};
  run.seed = seed;
  run.budget.seconds = 60.0;  // recorded, never reached
  const auto problem = registry().make_problem(run.problem, run.problem_options);
  RunSettings settings{seed, run.budget, pool, {}, time_cost};
  Recorded r;
  r.out = run_pipeline(registry(), *problem, run.pipeline, settings);
  r.record = make_run_record(registry(), *problem, run, r.out);
  return r;
}

nlohmann::json without_times(nlohmann::json record) {
  record.erase("seconds");
  record.erase("cost_seconds");
  for (auto& stage : record["stages"]) {
    stage.erase("seconds");
    stage.erase("cost_seconds");
  }
  return record;
}

TEST(RunRecord, HasEveryStableTopLevelKey) {
  const nlohmann::json record = record_of(1).record;
  for (const char* key :
       {"best_cost", "best_x", "evaluations", "iterations", "seconds", "stop_reason", "seed",
        "budget", "trace", "options", "plugins", "commit", "stages", "report"})
    EXPECT_TRUE(record.contains(key)) << key;
}

// cost_seconds only when the run timed the cost (RunSettings::time_cost), at the top and per stage.
TEST(RunRecord, CarriesCostSecondsOnlyWhenTheRunTimedTheCost) {
  const nlohmann::json plain = record_of(1).record;
  EXPECT_FALSE(plain.contains("cost_seconds"));
  EXPECT_FALSE(plain["stages"][0].contains("cost_seconds"));
  const Recorded timed = record_of(1, nullptr, true);
  EXPECT_EQ(timed.record["cost_seconds"].get<double>(), *timed.out.result.cost_seconds);
  EXPECT_GT(timed.record["cost_seconds"].get<double>(), 0.0);
  EXPECT_LE(timed.record["cost_seconds"].get<double>(), timed.record["seconds"].get<double>());
  double stages = 0;
  for (const auto& stage : timed.record["stages"]) stages += stage["cost_seconds"].get<double>();
  EXPECT_EQ(timed.record["cost_seconds"].get<double>(), stages);
  EXPECT_EQ(without_times(timed.record).dump(), without_times(plain).dump())
      << "timing changes nothing but the times";
}

TEST(RunRecord, ValuesAgreeWithTheRun) {
  const Recorded r = record_of(3);
  const nlohmann::json& record = r.record;
  const Result& result = r.out.result;
  EXPECT_EQ(record["best_cost"].get<double>(), result.best_cost);
  EXPECT_EQ(vector_from_json(record["best_x"], "best_x"), result.best_x);
  EXPECT_EQ(record["evaluations"], result.evaluations);
  EXPECT_EQ(record["iterations"], result.iterations);
  EXPECT_EQ(record["stop_reason"], "finished");
  EXPECT_EQ(record["seed"], 3);
  EXPECT_EQ(record["budget"]["seconds"], 60.0);
  EXPECT_TRUE(record["budget"]["evaluations"].is_null());
  EXPECT_EQ(record["commit"], build_commit());
  EXPECT_FALSE(record["commit"].get<std::string>().empty());
  EXPECT_EQ(record["trace"].size(), result.trace.size());
  EXPECT_EQ(record["stages"].size(), 2u);
  EXPECT_EQ(record["report"]["cost"].get<double>(), result.best_cost);
}

TEST(RunRecord, OptionsAreRecordedAfterDefaults) {
  const nlohmann::json options = record_of(1).record["options"];
  EXPECT_EQ(options["problem"], (nlohmann::json{{"dim", 4}}));
  ASSERT_EQ(options["solver"].size(), 2u);
  const nlohmann::json& pso = options["solver"][0];
  EXPECT_EQ(pso["population"], 12);
  EXPECT_EQ(pso["iterations"], 5);
  EXPECT_EQ(pso["w"], 0.7298);
  EXPECT_EQ(pso["vmax_fraction"], 0.5);
  EXPECT_EQ(options["solver"][1], (nlohmann::json{{"batch", 3}, {"iterations", 100}}));
}

TEST(RunRecord, PluginsAreNamedWithTheirVersions) {
  const nlohmann::json plugins = record_of(1).record["plugins"];
  ASSERT_EQ(plugins.size(), 3u);
  EXPECT_EQ(plugins[0]["name"], "rastrigin");
  EXPECT_EQ(plugins[0]["kind"], "problem");
  EXPECT_EQ(plugins[0]["version"], registry().find(ComponentKind::problem, "rastrigin").version);
  EXPECT_EQ(plugins[1]["name"], "pso");
  EXPECT_EQ(plugins[1]["version"], registry().find(ComponentKind::solver, "pso").version);
  EXPECT_EQ(plugins[2]["name"], "random_search");
  EXPECT_EQ(plugins[2]["version"], "0.1.0");
}

TEST(RunRecord, SameSeedGivesTheSameRecordApartFromTimes) {
  ThreadPool two(2);
  const std::string a = without_times(record_of(7).record).dump();
  const std::string b = without_times(record_of(7).record).dump();
  const std::string c = without_times(record_of(7, &two).record).dump();
  EXPECT_EQ(a, b);
  EXPECT_EQ(a, c);
  EXPECT_NE(a, without_times(record_of(8).record).dump());
}

TEST(RecordVectors, RoundTripEveryDoubleExactly) {
  Vector x(7);
  x << 0.1, 1.0 / 3.0, -0.0, 5e-324, 1.7976931348623157e308, -2.5, 1e-17;
  const Vector back = vector_from_json(nlohmann::json::parse(to_json(x).dump()), "x");
  ASSERT_EQ(back.size(), x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) EXPECT_EQ(back[i], x[i]) << i;
  EXPECT_TRUE(std::signbit(back[2]));
}

TEST(RecordVectors, RefusalsNameWhereAndTheEntry) {
  const Error e = test::expect_error([] { vector_from_json({1.0, "two", 3.0}, "x.json"); });
  EXPECT_TRUE(e.is_usage());
  EXPECT_STREQ(e.what(), "x.json: entry 1 is not a number");
  EXPECT_STREQ(test::expect_error([] {
                 vector_from_json({{"a", 1}}, "x.json");
               }).what(),
               "x.json: expected an array of numbers");
}

TEST(Trace, RoundTripsThroughJsonAndWritesCsvWithAHeader) {
  const std::vector<TraceRow> trace = {{1, 150, 12.5, 150, "map-compass"},
                                       {2, 300, 0.1, 0, ""},
                                       {3, 450, std::numeric_limits<double>::infinity(), 0, ""}};
  const std::vector<TraceRow> back = trace_from_json(nlohmann::json::parse(to_json(trace).dump()));
  ASSERT_EQ(back.size(), 3u);
  EXPECT_EQ(back[0].phase, "map-compass");
  EXPECT_EQ(back[0].population, 150);
  EXPECT_EQ(back[1].best_cost, 0.1);
  EXPECT_EQ(back[2].best_cost, std::numeric_limits<double>::infinity());
  const test::TempDir dir("trace_csv");
  write_trace_csv(trace, (dir / "trace.csv").string());
  const std::string csv = test::read_file(dir / "trace.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "iteration,evaluations,best_cost,population,phase");
  EXPECT_THAT(csv, HasSubstr("\n1,150,12.5,150,map-compass\n2,300,0.10000000000000001,0,\n"));
  const Error e = test::expect_error(
      [&] { write_trace_csv(trace, (dir / "no" / "such" / "dir.csv").string()); });
  EXPECT_THAT(e.what(), HasSubstr("cannot write trace file"));
}

TEST(RunRecord, AProblemThatIsNoPluginIsRecordedByNameAndOptionsAsGiven) {
  const test::FunctionProblem problem("from_python", 2, test::sum_of_squares);
  RunDescription run;
  run.problem = "from_python";
  run.problem_options = {{"c_tol", {0.0}}, {"penalty", 1e6}};
  run.problem_is_plugin = false;
  run.pipeline = parse_pipeline("random_search");
  run.pipeline.stages[0].options = {{"batch", 3}, {"iterations", 2}};
  RunSettings settings;
  const PipelineResult out = run_pipeline(registry(), problem, run.pipeline, settings);
  const nlohmann::json record = make_run_record(registry(), problem, run, out);
  EXPECT_EQ(record["problem"], "from_python");
  EXPECT_EQ(record["options"]["problem"], run.problem_options);
  ASSERT_EQ(record["plugins"].size(), 1u);
  EXPECT_EQ(record["plugins"][0]["name"], "random_search");
}

TEST(StopReasons, RoundTripThroughTheirNames) {
  for (const StopReason reason :
       {StopReason::finished, StopReason::converged, StopReason::evaluations,
        StopReason::iterations, StopReason::seconds, StopReason::target, StopReason::observer,
        StopReason::roundoff_limited, StopReason::failure})
    EXPECT_EQ(stop_reason_from_string(to_string(reason)), reason) << to_string(reason);
  EXPECT_THAT(test::expect_error([] { stop_reason_from_string("bored"); }).what(),
              HasSubstr("unknown stop reason 'bored'"));
}

}  // namespace
}  // namespace columba
