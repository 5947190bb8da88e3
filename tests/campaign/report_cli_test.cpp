// `columba report` end to end on campaigns/smoke.json: the page's provenance line, tables,
// figures and sentences, and the refusals of results it cannot vouch for.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "test_support.hpp"

namespace columba::test {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

const fs::path kSmoke = source_dir() / "campaigns" / "smoke.json";

// campaigns/smoke.json's results, written once for the whole program.
const fs::path& smoke_results() {
  static TempDir dir("report_smoke");
  static const fs::path results = [] {
    const auto bench = run_command(cli() + " bench " + kSmoke.string() + " --threads 1 --out " +
                                   (dir / "results").string());
    EXPECT_EQ(bench.exit_code, 0) << bench.err;
    return dir / "results" / "results.jsonl";
  }();
  return results;
}

CommandResult report(const fs::path& results, const fs::path& campaign, const fs::path& page,
                     const std::string& extra = "") {
  return run_command(cli() + " report " + results.string() + " --campaign " + campaign.string() +
                     " --out " + page.string() + " " + extra);
}

TEST(ReportCli, WritesTheProvenanceTablesFiguresAndSentences) {
  TempDir dir("report_page");
  const auto made =
      report(smoke_results(), kSmoke, dir / "docs" / "smoke.md", "--command './make.sh results'");
  ASSERT_EQ(made.exit_code, 0) << made.err;
  const std::string page = read_file(dir / "docs" / "smoke.md");
  EXPECT_THAT(page, HasSubstr("# Results: smoke\n\nA quick check of the campaign machinery"));
  EXPECT_THAT(page,
              HasSubstr("\nProvenance: 12 runs in `" + smoke_results().string() + "`; commit "));
  EXPECT_THAT(page, HasSubstr("; plugins pso "));
  EXPECT_THAT(page, HasSubstr(" cores"));
  EXPECT_THAT(page, HasSubstr("; command `./make.sh results`; newest record 20"));
  EXPECT_THAT(page, HasSubstr("## sphere5\n\n| pipeline | runs | mean cost | median cost |"));
  EXPECT_THAT(page, HasSubstr("\n| PSO-small | 3 |"));
  EXPECT_THAT(page, HasSubstr("## rastrigin5\n"));
  // Figures beside the page, linked relatively, without gnuplot's scripts and data.
  EXPECT_THAT(page, HasSubstr("](figures/smoke/convergence_sphere5.png)"));
  EXPECT_TRUE(fs::exists(dir / "docs" / "figures" / "smoke" / "convergence_sphere5.png"));
  EXPECT_FALSE(fs::exists(dir / "docs" / "figures" / "smoke" / "gnuplot"));
  EXPECT_THAT(page, HasSubstr("## What it says\n\n**sphere5.** PSO has the lowest mean cost ("));
  EXPECT_THAT(page, HasSubstr("significant at the 5% level"));
  EXPECT_THAT(page, HasSubstr("Fastest: "));
}

TEST(ReportCli, MissingResultsAreAUsageErrorNamingTheFile) {
  TempDir dir("report_missing");
  const auto made = report(dir / "nowhere" / "results.jsonl", kSmoke, dir / "p.md");
  EXPECT_EQ(made.exit_code, 2);
  EXPECT_THAT(made.err, HasSubstr("nowhere/results.jsonl"));
  EXPECT_FALSE(fs::exists(dir / "p.md"));
}

TEST(ReportCli, AMalformedLineIsAUsageErrorNamingTheFileAndLine) {
  TempDir dir("report_malformed");
  std::string text = read_file(smoke_results());
  text.insert(text.find('\n') + 1, "{not json\n");
  write_file(dir / "results.jsonl", text);
  const auto made = report(dir / "results.jsonl", kSmoke, dir / "p.md", "--no-figures");
  EXPECT_EQ(made.exit_code, 2);
  EXPECT_THAT(made.err, HasSubstr((dir / "results.jsonl").string() + ":2"));
  EXPECT_FALSE(fs::exists(dir / "p.md"));
}

TEST(ReportCli, ResultsOfAnotherCampaignAreRefused) {
  TempDir dir("report_other");
  auto other = nlohmann::json::parse(read_file(kSmoke));
  other["name"] = "other";
  write_file(dir / "other.json", other.dump());
  const auto renamed = report(smoke_results(), dir / "other.json", dir / "p.md", "--no-figures");
  EXPECT_EQ(renamed.exit_code, 2);
  EXPECT_THAT(renamed.err, HasSubstr("a record of campaign 'smoke', not of 'other'"));
  other["name"] = "smoke";
  other["seed"] = 8;
  write_file(dir / "changed.json", other.dump());
  const auto changed = report(smoke_results(), dir / "changed.json", dir / "p.md", "--no-figures");
  EXPECT_EQ(changed.exit_code, 2);
  EXPECT_THAT(changed.err, HasSubstr("written by another version of campaign 'smoke'"));
  other.erase("description");
  other["seed"] = 7;
  write_file(dir / "bare.json", other.dump());
  const auto bare = report(smoke_results(), dir / "bare.json", dir / "p.md", "--no-figures");
  EXPECT_EQ(bare.exit_code, 2);
  EXPECT_THAT(bare.err, HasSubstr("bare.json: no \"description\""));
  EXPECT_FALSE(fs::exists(dir / "p.md"));
}

TEST(ReportCli, PipelinesOfSeveralStagesGetTheTimeOfEachStage) {
  TempDir dir("report_stages");
  write_file(dir / "two.json", R"({"name": "two", "description": "Two stages.", "runs": 3,
    "seed": 5, "problems": [{"label": "sphere3", "problem": "sphere", "options": {"dim": 3}}],
    "pipelines": [{"label": "PSO+PSO", "solver": "pso -> pso",
                   "options": [{"population": 10, "iterations": 10}, {"population": 5}]},
                  {"label": "PSO", "solver": "pso", "options": {"population": 10, "iterations": 10}}]})");
  const auto bench = run_command(cli() + " bench " + (dir / "two.json").string() +
                                 " --threads 1 --out " + (dir / "results").string());
  ASSERT_EQ(bench.exit_code, 0) << bench.err;
  const auto made =
      report(dir / "results" / "results.jsonl", dir / "two.json", dir / "two.md", "--no-figures");
  ASSERT_EQ(made.exit_code, 0) << made.err;
  const std::string page = read_file(dir / "two.md");
  EXPECT_THAT(page, HasSubstr("Time per stage (median seconds over the runs):\n\n"
                              "| pipeline | stage 1 | stage 2 |\n|---|---|---|\n"
                              "| PSO+PSO | pso "));
  EXPECT_THAT(page, HasSubstr(" s | pso "));
  EXPECT_THAT(page, HasSubstr("\n| PSO | pso "));
  // A page of one-stage pipelines has no such table (the smoke campaign's).
  const auto smoke = report(smoke_results(), kSmoke, dir / "smoke.md", "--no-figures");
  ASSERT_EQ(smoke.exit_code, 0) << smoke.err;
  EXPECT_THAT(read_file(dir / "smoke.md"), ::testing::Not(HasSubstr("Time per stage")));
}

}  // namespace
}  // namespace columba::test
