// Every bad input to `columba run` and `columba evaluate` with its exit code (2 for usage, 1 for
// a failure during the run) and a message that names what was wrong and the valid choices.

#include "cli_test_support.hpp"

namespace columba {
namespace {

using test::columba;
using test::expect_usage_error;
using test::shell_quoted;
using ::testing::HasSubstr;

const std::string kSphere = "run --problem sphere --problem-opt dim=3 --seed 1 ";

TEST(CliErrors, UnknownSolverExits2AndListsPso) {
  expect_usage_error(columba("run --problem sphere --solver nosuch"),
                     {"unknown solver 'nosuch'", "pso"});
}

TEST(CliErrors, UnknownProblemExits2AndListsTheProblems) {
  expect_usage_error(columba("run --problem spere --solver pso"),
                     {"unknown problem 'spere'", "sphere", "rastrigin", "styblinski_tang"});
}

TEST(CliErrors, UnknownOptionsExit2AndListTheValidOnes) {
  expect_usage_error(columba(kSphere + "--solver pso --solver-opt popsize=10"),
                     {"solver 'pso': unknown option 'popsize'",
                      "population, iterations, w, c1, c2, vmax_fraction"});
  expect_usage_error(columba("run --problem sphere --problem-opt size=3 --solver pso"),
                     {"problem 'sphere': unknown option 'size'; valid options: dim"});
}

TEST(CliErrors, BadOptionValuesExit2NamingKeyAndValue) {
  expect_usage_error(columba(kSphere + "--solver pso --solver-opt population=abc"),
                     {"solver 'pso': option 'population' must be an integer, got 'abc'"});
  expect_usage_error(columba(kSphere + "--solver pso --solver-opt population=1"),
                     {"option 'population' must be in [2, ", "got '1'"});
  expect_usage_error(columba(kSphere + "--solver pso --solver-opt w=fast"),
                     {"option 'w' must be a finite number, got 'fast'"});
  expect_usage_error(columba("run --problem sphere --problem-opt dim=0 --solver pso"),
                     {"problem 'sphere': option 'dim' must be in [1, 100000], got '0'"});
}

TEST(CliErrors, MalformedKeyValueExits2) {
  expect_usage_error(columba("run --problem sphere --problem-opt dim30 --solver pso"),
                     {"--problem-opt expects KEY=VALUE, got 'dim30'"});
  expect_usage_error(columba(kSphere + "--solver pso --solver-opt =5"),
                     {"--solver-opt expects KEY=VALUE, got '=5'"});
}

TEST(CliErrors, MissingProblemOrSolverExits2) {
  expect_usage_error(columba("run --solver pso"), {"--problem"});
  expect_usage_error(columba("run --problem sphere"), {"--solver", "--pipeline"});
}

TEST(CliErrors, BadFlagValuesExit2) {
  expect_usage_error(columba(kSphere + "--solver pso --budget-evals 0"), {"--budget-evals"});
  expect_usage_error(columba(kSphere + "--solver pso --budget-evals many"), {"--budget-evals"});
  expect_usage_error(columba(kSphere + "--solver pso --threads -1"), {"--threads"});
  // A thread count beyond the pool's limit is refused before any thread starts, naming the limit.
  expect_usage_error(columba(kSphere + "--solver pso --threads 999999 --budget-evals 1000"),
                     {"--threads", "256"});
  expect_usage_error(columba(kSphere + "--solver pso --seed x"), {"--seed"});
  expect_usage_error(columba(kSphere + "--solver pso --no-such-flag"), {"--no-such-flag"});
}

TEST(CliErrors, ASeedOutsideSixtyFourUnsignedBitsExits2) {
  // A seed the run cannot use must be refused, not silently replaced by another one: the record
  // would then name a seed the user never gave.
  for (const char* seed : {"-1", "18446744073709551616"}) {
    const auto r = columba(kSphere.substr(0, kSphere.find("--seed")) + "--solver pso --seed " +
                           seed + " --solver-opt iterations=1");
    expect_usage_error(r, {"--seed"});
  }
}

TEST(CliErrors, AStageOptionWithoutItsStageExits2) {
  expect_usage_error(
      columba(kSphere + "--solver 'pso -> random_search' --solver-opt batch=2", {"probes"}),
      {"name the stage, e.g. 1.batch or pso.batch"});
  expect_usage_error(columba(kSphere + "--solver 'pso ->'"), {"has an empty stage"});
}

TEST(CliErrors, APipelineFileWithASyntaxErrorExits2WithLineAndColumn) {
  const test::TempDir dir("cli_bad_pipeline");
  const auto file = dir / "pipeline.json";
  test::write_file(file, "{\"stages\": [\n  \"pso\",\n  ]\n}\n");
  expect_usage_error(columba(kSphere + "--pipeline " + shell_quoted(file.string())),
                     {file.string() + ":3:3: JSON syntax error"});
}

TEST(CliErrors, APipelineFileWithAnUnknownKeyExits2NamingTheFile) {
  const test::TempDir dir("cli_bad_pipeline_key");
  const auto file = dir / "pipeline.json";
  test::write_file(file, R"({"stages": ["pso"], "stops": 3})");
  expect_usage_error(
      columba(kSphere + "--pipeline " + shell_quoted(file.string())),
      {file.string() + ": unknown pipeline key \"stops\"; valid keys: stages, budget"});
  expect_usage_error(columba(kSphere + "--pipeline /no/such/pipeline.json"), {"--pipeline"});
}

TEST(CliErrors, AProblemThatThrowsDuringARunExits1NamingIt) {
  const auto r = columba(
      "run --problem throwing --solver pso --seed 1 "
      "--solver-opt population=10 --solver-opt iterations=3",
      {"faulty"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("problem 'throwing' failed at x = ["));
  EXPECT_THAT(r.err, HasSubstr("deliberate failure in evaluate"));
}

TEST(CliErrors, AProblemThatReturnsNanDuringARunExits1NamingIt) {
  const auto r = columba(
      "run --problem nan_cost --problem-opt from=0.5 --solver pso --seed 1 "
      "--solver-opt population=20 --solver-opt iterations=50",
      {"faulty"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("problem 'nan_cost' returned NaN at x = ["));
}

TEST(CliErrors, AnUndeclaredInfiniteCostExits1) {
  const auto r = columba(
      "run --problem inf_cost --solver pso --seed 1 --solver-opt population=5 "
      "--solver-opt iterations=2",
      {"faulty"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("problem 'inf_cost' returned an infinite cost"));
}

TEST(CliErrors, AnUnwritableJsonFileIsReportedByName) {
  const auto r =
      columba(kSphere + "--solver pso --solver-opt iterations=1 --json /no/such/dir/run.json");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_FALSE(test::crashed(r));
  EXPECT_THAT(r.err, HasSubstr("/no/such/dir/run.json"));
}

}  // namespace
}  // namespace columba
