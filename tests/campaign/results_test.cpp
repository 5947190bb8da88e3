// results.jsonl: appended records, a torn last line detected and dropped, corruption refused.

#include "columba/campaign/results.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "columba/error.hpp"
#include "test_support.hpp"

namespace columba::campaign {
namespace {

TEST(ResultsFile, AppendedRecordsReadBack) {
  test::TempDir dir("results_append");
  const auto file = dir / "results.jsonl";
  EXPECT_TRUE(scan_results(file).records.empty());  // a missing file is an empty campaign
  {
    ResultsWriter writer(file);
    writer.append({{"run", 0}, {"best_cost", 1.5}});
    writer.append({{"run", 1}, {"best_cost", 0.1 + 0.2}});
  }
  const ResultsScan scan = scan_results(file);
  ASSERT_EQ(scan.records.size(), 2u);
  EXPECT_TRUE(scan.torn.empty());
  EXPECT_EQ(scan.records[1]["best_cost"].get<double>(), 0.1 + 0.2);  // exact round trip
  EXPECT_EQ(scan.good_bytes, std::filesystem::file_size(file));
}

TEST(ResultsFile, TornLastLineWithoutNewlineIsDropped) {
  test::TempDir dir("results_torn");
  const auto file = dir / "results.jsonl";
  const std::string good = "{\"run\":0,\"best_cost\":1}\n{\"run\":1,\"best_cost\":1}\n";
  test::write_file(file, good + "{\"run\":2,\"best_co");
  const ResultsScan scan = scan_results(file);
  EXPECT_EQ(scan.records.size(), 2u);
  EXPECT_NE(scan.torn.find("line 3 has no newline"), std::string::npos);
  EXPECT_EQ(scan.good_bytes, good.size());
  drop_torn_line(file, scan);
  EXPECT_EQ(test::read_file(file), good);
  EXPECT_TRUE(scan_results(file).torn.empty());
}

TEST(ResultsFile, InvalidLastLineIsTornButInvalidEarlierLineIsCorruption) {
  test::TempDir dir("results_invalid");
  const auto file = dir / "results.jsonl";
  test::write_file(file, "{\"run\":0,\"best_cost\":1}\n{\"run\":\n");
  const ResultsScan scan = scan_results(file);
  EXPECT_EQ(scan.records.size(), 1u);
  EXPECT_NE(scan.torn.find("line 2 is not a complete record (column 8: JSON syntax error: "),
            std::string::npos)
      << scan.torn;
  test::write_file(file, "{\"run\":0,\"best_cost\":1}\n{\"run\":\n{\"run\":2,\"best_cost\":1}\n");
  try {
    scan_results(file);
    FAIL() << "a corrupt middle line was accepted";
  } catch (const Error& e) {
    EXPECT_TRUE(e.is_usage());
    EXPECT_NE(std::string(e.what()).find("results.jsonl:2: not a results record (column 8: JSON"),
              std::string::npos)
        << e.what();
  }
}

TEST(ResultsFile, ARunFoundTwiceIsKeptOnceAtItsFirstLine) {
  test::TempDir dir("results_duplicates");
  const auto file = dir / "results.jsonl";
  const std::string a =
      R"({"problem_label": "p", "pipeline_label": "s", "run": 0, "best_cost": 1})";
  const std::string b =
      R"({"problem_label": "p", "pipeline_label": "s", "run": 1, "best_cost": 2})";
  const std::string a_again =
      R"({"problem_label": "p", "pipeline_label": "s", "run": 0, "best_cost": 3})";
  test::write_file(file, a + "\n" + b + "\n" + a_again + "\n");
  const ResultsScan scan = scan_results(file);
  ASSERT_EQ(scan.records.size(), 2u);
  EXPECT_EQ(scan.records[0]["best_cost"], 1);
  EXPECT_EQ(scan.records[1]["best_cost"], 2);
  EXPECT_TRUE(scan.torn.empty());
}

TEST(ResultsFile, AMalformedRecordIsAUsageErrorNamingFileLineAndKey) {
  test::TempDir dir("results_malformed");
  const auto file = dir / "results.jsonl";
  test::write_file(file, "{\"run\": 0, \"best_cost\": \"abc\"}\n");
  try {
    scan_results(file);
    FAIL() << "a text cost was accepted";
  } catch (const Error& e) {
    EXPECT_TRUE(e.is_usage());
    EXPECT_NE(std::string(e.what()).find(
                  "results.jsonl:1: \"best_cost\" must be a number or null, got \"abc\""),
              std::string::npos)
        << e.what();
  }
}

TEST(ResultsFile, ReadersRefuseMissingOrEmptyFiles) {
  test::TempDir dir("results_readers");
  EXPECT_THROW(read_results(dir / "none.jsonl"), Error);
  test::write_file(dir / "torn.jsonl", "{\"run\"");
  EXPECT_THROW(read_results(dir / "torn.jsonl"), Error);
}

}  // namespace
}  // namespace columba::campaign
