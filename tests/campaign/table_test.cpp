// `columba table`'s statistics and layouts on hand-made records with known answers.

#include "columba/campaign/table.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "columba/error.hpp"

namespace columba::campaign {
namespace {

nlohmann::json record(const std::string& problem, const std::string& pipeline, int run, double cost,
                      bool feasible = true) {
  return {{"problem_label", problem},
          {"pipeline_label", pipeline},
          {"run", run},
          {"best_cost", cost},
          {"seconds", 0.1},
          {"evaluations", 1000 + run},
          {"best_known_cost", 2.0},
          {"report", {{"path_length", 10 * cost}, {"feasible", feasible}}}};
}

// map1: A = {1, 2, 3, 4}, B = {5, 6, 7, 8}; map2: A = {1, 2, 2, 3}, B = {2, 3, 4, 5, 5} (the
// samples of statistics_test.cpp, whose p-values are worked out there: 0.0303828 and 0.0785459).
std::vector<nlohmann::json> records() {
  std::vector<nlohmann::json> all;
  const std::vector<double> a1{1, 2, 3, 4}, b1{5, 6, 7, 8}, a2{1, 2, 2, 3}, b2{2, 3, 4, 5, 5};
  for (int i = 0; i < 4; ++i) all.push_back(record("map1", "A", i, a1[i]));
  for (int i = 0; i < 4; ++i) all.push_back(record("map1", "B", i, b1[i], i != 0));
  for (int i = 0; i < 4; ++i) all.push_back(record("map2", "A", i, a2[i]));
  for (int i = 0; i < 5; ++i) all.push_back(record("map2", "B", i, b2[i]));
  return all;
}

// The long layout as CSV lines, the header first.
std::vector<std::string> long_csv(const CampaignTable& table) {
  std::ostringstream csv;
  long_layout(table).print_csv(csv);
  std::istringstream text(csv.str());
  std::vector<std::string> lines;
  for (std::string line; std::getline(text, line);) lines.push_back(line);
  return lines;
}

TEST(CampaignTable, StatisticsPerProblemAndPipeline) {
  const CampaignTable table = build_table(records(), "A");
  ASSERT_EQ(table.rows.size(), 4u);
  const TableRow& a1 = table.rows[0];
  EXPECT_EQ(a1.problem, "map1");
  EXPECT_EQ(a1.pipeline, "A");
  EXPECT_DOUBLE_EQ(a1.cost.mean, 2.5);
  EXPECT_DOUBLE_EQ(a1.path_length->mean, 25);
  EXPECT_DOUBLE_EQ(*a1.ratio_to_best, (0.5 + 1 + 1.5 + 2) / 4);
  EXPECT_DOUBLE_EQ(a1.evaluations.mean, 1001.5);
  EXPECT_FALSE(a1.test.has_value());  // the reference is not tested against itself
  const TableRow& b1 = table.rows[1];
  EXPECT_DOUBLE_EQ(*b1.feasible_share, 0.75);
  EXPECT_NEAR(b1.test->p, 0.03038282197657751, 1e-12);
  const TableRow& b2 = table.rows[3];
  EXPECT_EQ(b2.cost.count, 5u);
  EXPECT_NEAR(b2.test->p, 0.0785458509511907, 1e-12);
  // Holm over the two comparisons: 2 · 0.0303828 = 0.0607656, then max(0.0607656, 0.0785459).
  EXPECT_NEAR(*b1.p_holm, 2 * 0.03038282197657751, 1e-12);
  EXPECT_NEAR(*b2.p_holm, 0.0785458509511907, 1e-12);
}

TEST(CampaignTable, ReferenceDefaultsToTheFirstPipelineAndMustExist) {
  EXPECT_EQ(build_table(records(), "").reference, "A");
  EXPECT_EQ(build_table(records(), "B").rows[0].test.has_value(), true);
  try {
    build_table(records(), "C");
    FAIL() << "an unknown reference was accepted";
  } catch (const Error& e) {
    EXPECT_TRUE(e.is_usage());
    EXPECT_NE(std::string(e.what()).find("known: A, B"), std::string::npos);
  }
}

TEST(CampaignTable, LongLayoutHasEveryColumn) {
  const auto lines = long_csv(build_table(records(), "A"));
  ASSERT_GE(lines.size(), 3u);
  const std::string &header = lines[0], &first = lines[1], &second = lines[2];
  EXPECT_EQ(header,
            "problem,pipeline,runs,mean path length,mean cost,mean time (ms),std cost,median cost,"
            "best cost,worst cost,mean J/J_best,feasible,mean evaluations,p vs A,p (Holm)");
  EXPECT_EQ(first, "map1,A,4,25,2.5,100,1.291,2.5,1,4,1.25,100%,1001.5,-,-");
  EXPECT_EQ(second, "map1,B,4,65,6.5,100,1.291,6.5,5,8,3.25,75%,1001.5,0.0304,0.0608");
}

TEST(CampaignTable, PaperLayoutIsTable2) {
  std::ostringstream csv;
  paper_layout(build_table(records(), "A")).print_csv(csv);
  EXPECT_EQ(csv.str(),
            "pipeline,path length map1,path length map2,cost map1,cost map2,time (ms) map1,time "
            "(ms) map2\n"
            "A,25,20,2.5,2,100,100\n"
            "B,65,38,6.5,3.8,100,100\n");
}

// map1's runs report a max turn equal to their cost (A = {1, 2, 3, 4}, B = {5, 6, 7, 8}: the
// p-value 0.0303828 above); map2's report none, so map2 gets no turn statistics and no test.
std::vector<nlohmann::json> records_with_turns() {
  auto all = records();
  for (auto& r : all)
    if (r["problem_label"] == "map1") r["report"]["max_turn_deg"] = r["best_cost"];
  return all;
}

TEST(CampaignTable, SmoothnessKeysGetTheirOwnTestsWhenReported) {
  const CampaignTable table = build_table(records_with_turns(), "A");
  ASSERT_EQ(tested_report_metrics()[0].key, std::string("max_turn_deg"));
  const TableRow& a1 = table.rows[0];
  const TableRow& b1 = table.rows[1];
  ASSERT_TRUE(a1.metrics[0].has_value());
  EXPECT_DOUBLE_EQ(a1.metrics[0]->summary.mean, 2.5);
  EXPECT_FALSE(a1.metrics[0]->test.has_value());  // the reference itself
  ASSERT_TRUE(b1.metrics[0].has_value());
  EXPECT_DOUBLE_EQ(b1.metrics[0]->summary.mean, 6.5);
  EXPECT_NEAR(b1.metrics[0]->test->p, 0.03038282197657751, 1e-12);
  EXPECT_NEAR(*b1.metrics[0]->p_holm, 0.03038282197657751, 1e-12);  // its family has one test
  EXPECT_NEAR(*b1.p_holm, 2 * 0.03038282197657751, 1e-12);  // the cost's family is unchanged
  EXPECT_FALSE(b1.metrics[1].has_value());                  // no mean turn reported
  EXPECT_FALSE(table.rows[3].metrics[0].has_value());       // map2 reports no turn

  const auto lines = long_csv(table);
  ASSERT_GE(lines.size(), 3u);
  const std::string &header = lines[0], &second = lines[2];
  EXPECT_EQ(header,
            "problem,pipeline,runs,mean path length,mean cost,mean time (ms),std cost,median cost,"
            "best cost,worst cost,mean J/J_best,feasible,mean evaluations,p vs A,p (Holm),"
            "max turn (deg),p max turn (Holm)");
  EXPECT_EQ(second, "map1,B,4,65,6.5,100,1.291,6.5,5,8,3.25,75%,1001.5,0.0304,0.0608,6.5,0.0304");
}

// map1's runs timed the cost: run r spent 0.025·(r + 1) of its 0.1 s in it, so A's share outside
// is 1 − mean(0.25, 0.5, 0.75, 1) = 37.5 %; one of map2's B runs did not time it, so no share.
TEST(CampaignTable, OutsideCostIsTheMeanShareOfTheRunsTimeOutsideTheCost) {
  auto all = records();
  for (auto& r : all)
    if (r["problem_label"] == "map1") r["cost_seconds"] = 0.025 * (r["run"].get<int>() + 1);
  for (auto& r : all)
    if (r["problem_label"] == "map2" && r["pipeline_label"] == "A") r["cost_seconds"] = 0.05;
  all.back()["cost_seconds"] = 0.05;  // map2 / B: one run of five
  const CampaignTable table = build_table(all, "A");
  EXPECT_DOUBLE_EQ(*table.rows[0].outside_cost_share, 0.375);
  EXPECT_DOUBLE_EQ(*table.rows[2].outside_cost_share, 0.5);
  EXPECT_FALSE(table.rows[3].outside_cost_share.has_value());

  const auto lines = long_csv(table);
  ASSERT_EQ(lines.size(), 5u);
  const std::string &header = lines[0], &first = lines[1], &last = lines[4];
  EXPECT_EQ(header,
            "problem,pipeline,runs,mean path length,mean cost,mean time (ms),outside cost,std cost,"
            "median cost,best cost,worst cost,mean J/J_best,feasible,mean evaluations,p vs A,"
            "p (Holm)");
  EXPECT_EQ(first, "map1,A,4,25,2.5,100,37.5%,1.291,2.5,1,4,1.25,100%,1001.5,-,-");
  EXPECT_EQ(last.substr(0, last.find(",-,") + 2), "map2,B,5,38,3.8,100,-");
  // Records that never timed the cost keep the layout of LongLayoutHasEveryColumn.
  EXPECT_EQ(long_csv(build_table(records(), "A"))[0].find("outside cost"), std::string::npos);
}

TEST(CampaignTable, RecordsWithoutLabelsAreRefused) {
  EXPECT_THROW(build_table({nlohmann::json{{"best_cost", 1.0}}}, ""), Error);
}

}  // namespace
}  // namespace columba::campaign
