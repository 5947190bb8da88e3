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

}  // namespace
}  // namespace columba
