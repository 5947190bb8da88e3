// `columba plugins` and `columba plugins show`, over the bundled plugins and over the test-plugin
// cases given through COLUMBA_PLUGIN_PATH (broken files, an ABI mismatch, duplicate names).

#include <cstdlib>

#include "cli_test_support.hpp"
#include "columba/abi.hpp"

namespace columba {
namespace {

using test::columba;
using test::row_of;
using ::testing::HasSubstr;
using ::testing::MatchesRegex;

const char* const kBenchmarks[] = {"sphere",   "rosenbrock", "rastrigin",      "ackley",
                                   "griewank", "schwefel",   "styblinski_tang"};

TEST(CliPlugins, ListsPsoAndTheSevenBenchmarksWithKindVersionAndFile) {
  const auto r = columba("plugins");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const std::string header = test::lines_of(r.out).at(0);
  EXPECT_THAT(header, MatchesRegex("name +kind +version +file +summary *"));
  EXPECT_THAT(row_of(r.out, "pso"), MatchesRegex("pso +solver +[0-9.]+ +columba_pso\\.so +.+"));
  for (const char* name : kBenchmarks)
    EXPECT_THAT(row_of(r.out, name),
                MatchesRegex(std::string(name) + " +problem +[0-9.]+ +columba_benchmarks\\.so +.+"))
        << name;
  EXPECT_THAT(r.out, HasSubstr("Searched: " + test::plugin_dir().lexically_normal().string()));
  EXPECT_THAT(r.out, ::testing::Not(HasSubstr("failed to load")));
}

TEST(CliPlugins, TheListingFitsTheWidthWithSummariesCutAtAWord) {
  ::setenv("COLUMNS", "120", 1);
  const auto r = columba("plugins");
  ::unsetenv("COLUMNS");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const std::string& line : test::lines_of(r.out)) {
    if (line.empty()) break;  // the components' table ends at the first blank line
    EXPECT_LE(line.size(), 120u) << line;
  }
  EXPECT_THAT(r.out, HasSubstr("...\n"));  // a cut summary ends in "...", at a word boundary
  EXPECT_THAT(r.out, HasSubstr("`columba plugins show NAME` prints one whole"));
}

TEST(CliPlugins, ShowPsoGivesEveryOptionWithTypeDefaultAndRange) {
  const auto r = columba("plugins show pso");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("pso (solver, version "));
  EXPECT_THAT(r.out, HasSubstr("columba_pso.so"));
  EXPECT_THAT(row_of(r.out, "option"),
              MatchesRegex("option +type +default +allowed +description *"));
  EXPECT_THAT(row_of(r.out, "population"),
              MatchesRegex("population +integer +150 +\\[2, [0-9]+\\] +.+"));
  // iterations has no fixed default: 200 without a budget, else until the budget (its doc says so).
  EXPECT_THAT(row_of(r.out, "iterations"),
              MatchesRegex("iterations +integer +(200|\\(unset\\)) +.*200.*"));
  EXPECT_THAT(row_of(r.out, "w"), MatchesRegex("w +real +0\\.7298 +.+"));
  EXPECT_THAT(row_of(r.out, "c1"), MatchesRegex("c1 +real +1\\.49618 +.+"));
  EXPECT_THAT(row_of(r.out, "c2"), MatchesRegex("c2 +real +1\\.49618 +.+"));
  EXPECT_THAT(row_of(r.out, "vmax_fraction"), MatchesRegex("vmax_fraction +real +0\\.5 +.+"));
}

TEST(CliPlugins, ShowAProblemGivesItsDimOption) {
  const auto r = columba("plugins show rastrigin");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("rastrigin (problem, version "));
  EXPECT_THAT(row_of(r.out, "dim"), MatchesRegex("dim +integer +30 +\\[1, 100000\\] +.+"));
}

TEST(CliPlugins, ShowShowsBooleanAndOptionlessPlugins) {
  const auto faulty = columba("plugins show inf_cost", {"faulty"});
  ASSERT_EQ(faulty.exit_code, 0) << faulty.err;
  EXPECT_THAT(row_of(faulty.out, "declared"),
              MatchesRegex("declared +boolean +false +true [|] false +.+"));
  const auto corner = columba("plugins show far_corner", {"probes"});
  ASSERT_EQ(corner.exit_code, 0) << corner.err;
  EXPECT_THAT(corner.out, HasSubstr("No options."));
}

TEST(CliPlugins, ShowAnUnknownNameIsAUsageErrorListingTheKnownOnes) {
  const auto r = columba("plugins show nosuch");
  test::expect_usage_error(r, {"unknown plugin 'nosuch'", "pso", "sphere", "styblinski_tang"});
}

TEST(CliPlugins, PluginPathAddsFolders) {
  const auto r = columba("plugins", {"probes", "faulty"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(row_of(r.out, "random_search"),
              MatchesRegex("random_search +solver +0\\.1\\.0 +columba_test_probes\\.so +.+"));
  EXPECT_THAT(row_of(r.out, "nan_cost"),
              MatchesRegex("nan_cost +problem +.+columba_test_faulty\\.so +.+"));
  EXPECT_NE(row_of(r.out, "pso"), "");
  EXPECT_THAT(r.out, HasSubstr(test::test_plugin_dir("faulty").string()));
}

TEST(CliPlugins, BrokenFilesAreReportedAndTheOthersStillListed) {
  const auto r = columba("plugins", {"broken"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(row_of(r.out, "survivor"), "");
  EXPECT_NE(row_of(r.out, "pso"), "");
  EXPECT_THAT(r.out, HasSubstr("Files that failed to load"));
  const std::string folder = test::test_plugin_dir("broken").string();
  for (const char* file :
       {"broken.so", "truncated.so", "not_a_plugin.so", "columba_test_throwing_descriptor.so"}) {
    EXPECT_THAT(r.out, HasSubstr(folder + "/" + file)) << file;
    EXPECT_THAT(r.err, HasSubstr("warning: skipped plugin " + folder + "/" + file)) << file;
  }
}

TEST(CliPlugins, APluginCutShortIsReportedNotACrash) {
  // Intact program headers whose segments lie past the end of the file: glibc's dlopen maps them
  // and dies of SIGBUS touching them, so the registry must check the file before dlopen.
  const auto r = columba("plugins", {"truncated"});
  ASSERT_FALSE(test::crashed(r)) << "exit " << r.exit_code;
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(row_of(r.out, "pso"), "");
  EXPECT_THAT(r.err, HasSubstr("skipped plugin " +
                               (test::test_plugin_dir("truncated") / "truncated.so").string()));
  EXPECT_THAT(r.err, HasSubstr("is truncated"));
}

TEST(CliPlugins, AnAbiMismatchNamesTheFileAndBothVersions) {
  const auto r = columba("plugins", {"abi"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(row_of(r.out, "from_the_future"), "");
  EXPECT_THAT(r.err,
              HasSubstr((test::test_plugin_dir("abi") / "columba_test_abi_mismatch.so").string()));
  EXPECT_THAT(r.err, HasSubstr("ABI version 999"));
  EXPECT_THAT(r.err, HasSubstr("ABI version " + std::to_string(kAbiVersion)));
}

TEST(CliPlugins, OtherEigenSettingsNameTheFileBothValuesAndTheFix) {
  const auto r = columba("plugins", {"eigen"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(row_of(r.out, "misaligned"), "");
  EXPECT_THAT(
      r.err,
      HasSubstr((test::test_plugin_dir("eigen") / "columba_test_eigen_mismatch.so").string() +
                ": was built with Eigen settings that differ"));
  EXPECT_THAT(r.err, HasSubstr("EIGEN_MAX_ALIGN_BYTES=32 where Columba has "));
  EXPECT_THAT(r.err, HasSubstr("docs/plugins.md"));
}

TEST(CliPlugins, DuplicateNamesAreAnErrorNamingBothFiles) {
  const auto r = columba("plugins", {"duplicate"});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_FALSE(test::crashed(r)) << r.exit_code;
  const auto folder = test::test_plugin_dir("duplicate");
  EXPECT_THAT(r.err, HasSubstr("solver 'twin'"));
  EXPECT_THAT(r.err, HasSubstr((folder / "columba_test_twin_a.so").string()));
  EXPECT_THAT(r.err, HasSubstr((folder / "columba_test_twin_b.so").string()));
}

TEST(CliHelp, EverySubcommandHasHelp) {
  for (const std::string command : {"", "plugins ", "plugins show ", "run ", "evaluate "}) {
    const auto r = columba(command + "--help");
    EXPECT_EQ(r.exit_code, 0) << command << r.err;
    EXPECT_THAT(r.out, HasSubstr("Usage")) << command;
  }
  EXPECT_THAT(columba("run --help").out, HasSubstr("--budget-evals"));
  EXPECT_THAT(columba("evaluate --help").out, HasSubstr("--x"));
  EXPECT_THAT(columba("--help").out, HasSubstr("plugins"));
}

TEST(CliHelp, NoOrAnUnknownSubcommandIsAUsageError) {
  EXPECT_EQ(columba("").exit_code, 2);
  EXPECT_EQ(columba("frobnicate").exit_code, 2);
}

}  // namespace
}  // namespace columba
