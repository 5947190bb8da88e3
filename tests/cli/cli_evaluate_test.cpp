// `columba evaluate`: the report of a decision vector read from a file, and its refusals.

#include "cli_test_support.hpp"

namespace columba {
namespace {

using test::columba;
using test::expect_usage_error;
using test::shell_quoted;
using ::testing::HasSubstr;

class CliEvaluate : public ::testing::Test {
 protected:
  std::string x_file(const std::string& text) {
    const auto file = dir_ / "x.txt";
    test::write_file(file, text);
    return shell_quoted(file.string());
  }
  test::TempDir dir_{"cli_evaluate"};
};

TEST_F(CliEvaluate, ReportsTheCostOfAPointOnSphere) {
  const auto r =
      columba("evaluate --problem sphere --problem-opt dim=3 --x " + x_file("1 -2\n3\n"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json report = nlohmann::json::parse(r.out);
  EXPECT_EQ(report["cost"], 14.0);
  EXPECT_EQ(report["in_bounds"], true);
  EXPECT_EQ(report["best_known_cost"], 0.0);
  EXPECT_DOUBLE_EQ(report["distance_to_optimum"].get<double>(), std::sqrt(14.0));
}

TEST_F(CliEvaluate, APointOutsideTheBoundsIsEvaluatedAndSaidToBeOutside) {
  const auto r = columba("evaluate --problem sphere --problem-opt dim=2 --x " + x_file("6 0"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json report = nlohmann::json::parse(r.out);
  EXPECT_EQ(report["cost"], 36.0);
  EXPECT_EQ(report["in_bounds"], false);
}

TEST_F(CliEvaluate, AWrongLengthExits2NamingBothLengths) {
  const std::string file = x_file("1 2");
  expect_usage_error(columba("evaluate --problem sphere --problem-opt dim=3 --x " + file),
                     {"x.txt: 2 values, but problem 'sphere' has dimension 3"});
}

TEST_F(CliEvaluate, ANonNumberExits2NamingTheEntry) {
  expect_usage_error(
      columba("evaluate --problem sphere --problem-opt dim=3 --x " + x_file("1 two 3")),
      {"x.txt: 'two' is not a number (entry 2)"});
}

TEST_F(CliEvaluate, ExactlyOneSourceOfThePointIsRequired) {
  expect_usage_error(columba("evaluate --problem sphere"),
                     {"give exactly one of --x FILE and --waypoints FILE.csv"});
  expect_usage_error(columba("evaluate --problem sphere --x /no/such/x.txt"), {"--x"});
  const auto csv = dir_ / "w.csv";
  test::write_file(csv, "x,y,z\n1,2,3\n");
  expect_usage_error(columba("evaluate --problem sphere --waypoints " + shell_quoted(csv.string())),
                     {"problem 'sphere' does not take --waypoints; use --x"});
}

TEST_F(CliEvaluate, UnknownProblemExits2) {
  expect_usage_error(columba("evaluate --problem nosuch --x " + x_file("1")),
                     {"unknown problem 'nosuch'", "sphere"});
}

TEST_F(CliEvaluate, AProblemThatThrowsExits1NamingIt) {
  const auto r = columba("evaluate --problem throwing --x " + x_file("0.5 0.5"), {"faulty"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("deliberate failure in evaluate"));
}

// A path problem's cost from `run --path-out` fed back to `evaluate --waypoints`, with the
// endpoints the file carries and without them.
class CliPathRoundTrip : public CliEvaluate {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(test::plugin_dir() / "columba_uav_path.so"))
      GTEST_SKIP() << "columba_uav_path.so is not built";
  }
  static constexpr const char* kProblem = "--problem uav_path --problem-opt map=map1 ";

  // The best cost and path file of a short seeded PSO run.
  double run_to(const std::filesystem::path& path) {
    const auto record = dir_ / "run.json";
    const auto r =
        columba(std::string("run ") + kProblem +
                "--solver pso --solver-opt population=10 --solver-opt iterations=5 "
                "--seed 3 --threads 1 --path-out " +
                shell_quoted(path.string()) + " --json " + shell_quoted(record.string()));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return nlohmann::json::parse(test::read_file(record))["best_cost"].get<double>();
  }
  test::CommandResult evaluate(const std::filesystem::path& csv) {
    return columba(std::string("evaluate ") + kProblem + "--waypoints " +
                   shell_quoted(csv.string()));
  }
};

TEST_F(CliPathRoundTrip, APathWrittenByRunEvaluatesToTheSameCost) {
  const auto path = dir_ / "path.csv";
  const double cost = run_to(path);
  const auto with_endpoints = evaluate(path);
  ASSERT_EQ(with_endpoints.exit_code, 0) << with_endpoints.err;
  // The CSV holds world coordinates, the decision vector the problem's frame: equal to rounding.
  EXPECT_NEAR(nlohmann::json::parse(with_endpoints.out)["cost"].get<double>(), cost, 1e-9 * cost);
  // The same without its first and last line: the waypoints alone.
  auto lines = test::lines_of(test::read_file(path));
  std::string inner = lines.front() + "\n";
  for (std::size_t i = 2; i + 1 < lines.size(); ++i) inner += lines[i] + "\n";
  test::write_file(dir_ / "inner.csv", inner);
  const auto without = evaluate(dir_ / "inner.csv");
  ASSERT_EQ(without.exit_code, 0) << without.err;
  EXPECT_NEAR(nlohmann::json::parse(without.out)["cost"].get<double>(), cost, 1e-9 * cost);
}

TEST_F(CliPathRoundTrip, OtherCountsOrEndpointsExit2SayingWhatIsExpected) {
  const auto path = dir_ / "path.csv";
  run_to(path);
  auto lines = test::lines_of(test::read_file(path));
  const auto points = lines.size() - 1;  // after the header
  // The start moved by a metre: W + 2 points, but not the problem's endpoints.
  std::string moved = lines[0] + "\n";
  const auto comma = lines[1].find(',');
  moved += std::to_string(std::stod(lines[1].substr(0, comma)) + 1.0) + lines[1].substr(comma);
  for (std::size_t i = 2; i < lines.size(); ++i) moved += "\n" + lines[i];
  test::write_file(dir_ / "moved.csv", moved + "\n");
  expect_usage_error(evaluate(dir_ / "moved.csv"),
                     {"moved.csv: " + std::to_string(points) +
                          " points, but problem 'uav_path' "
                          "takes its " +
                          std::to_string(points - 2) + " waypoints (start and goal excluded), or " +
                          std::to_string(points) + " points whose first is its start (",
                      "and last its goal ("});
  std::string short_path = lines[0] + "\n" + lines[1] + "\n";
  test::write_file(dir_ / "short.csv", short_path);
  expect_usage_error(evaluate(dir_ / "short.csv"), {"short.csv: 1 points, but problem"});
}

}  // namespace
}  // namespace columba
