// The sentences of a results page, on hand-made records whose statistics are plain to see.

#include "columba/campaign/findings.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "columba/error.hpp"

namespace columba::campaign {
namespace {

using ::testing::HasSubstr;

nlohmann::json record(const std::string& pipeline, int run, double cost, bool feasible) {
  return {{"problem_label", "map1"},
          {"pipeline_label", pipeline},
          {"run", run},
          {"best_cost", cost},
          {"seconds", pipeline == "C" ? 0.001 : 0.1},
          {"evaluations", 1000},
          {"best_known_cost", 1.0},
          {"report", {{"feasible", feasible}}}};
}

// A: costs 1..6, all feasible; B: 7..12, all infeasible (higher than A in every run); C: the
// same as A, half feasible, and the fastest.
std::vector<nlohmann::json> records() {
  std::vector<nlohmann::json> all;
  for (int i = 0; i < 6; ++i) all.push_back(record("A", i, 1 + i, true));
  for (int i = 0; i < 6; ++i) all.push_back(record("B", i, 7 + i, false));
  for (int i = 0; i < 6; ++i) all.push_back(record("C", i, 1 + i, i % 2 == 0));
  return all;
}

std::string all_of(const std::vector<std::string>& sentences) {
  std::string text;
  for (const auto& s : sentences) text += s + "\n";
  return text;
}

TEST(Findings, SayWhichPipelineIsBestWhatDiffersAndHowOftenItIsFeasible) {
  const std::string text = all_of(findings(build_table(records(), "A"), "map1"));
  EXPECT_THAT(text, HasSubstr("A and C tie for the lowest mean cost (3.5); A and C tie for the "
                              "lowest median cost (3.5)."));
  EXPECT_THAT(text, HasSubstr("B's costs are higher than A's (Holm-corrected p = "));
  EXPECT_THAT(text, HasSubstr("No difference from A is significant at the 5% level "
                              "(Holm-corrected p): C 1."));
  EXPECT_THAT(text, HasSubstr("Feasible runs: A 100%, B 0% and C 50%."));
  EXPECT_THAT(text, HasSubstr("Closest to the best known cost: A and C (mean J/J_best 3.5)."));
  EXPECT_THAT(text, HasSubstr("Fastest: C (1 ms a run)."));
}

TEST(Findings, OnePipelineAloneHasNothingToCompare) {
  std::vector<nlohmann::json> one;
  for (int i = 0; i < 3; ++i) one.push_back(record("A", i, 1 + i, true));
  const std::string text = all_of(findings(build_table(one, ""), "map1"));
  EXPECT_THAT(text, HasSubstr("A has the lowest mean cost (2) and the lowest median cost (2)."));
  EXPECT_THAT(text, HasSubstr("Only the reference, A, ran here."));
  EXPECT_THAT(text, HasSubstr("Every run of every pipeline is feasible."));
}

TEST(Findings, AnUnknownProblemIsAUsageError) {
  try {
    findings(build_table(records(), "A"), "map9");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_TRUE(e.is_usage());
    EXPECT_THAT(e.what(), HasSubstr("no results for problem 'map9'"));
  }
}

}  // namespace
}  // namespace columba::campaign
