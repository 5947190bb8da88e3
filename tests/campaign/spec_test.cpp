// Campaign files: parsing, seed derivation and the refusal of a changed campaign.

#include "columba/campaign/spec.hpp"

#include <gtest/gtest.h>

#include "columba/campaign/diff.hpp"
#include "columba/error.hpp"
#include "columba/random.hpp"

namespace columba::campaign {
namespace {

nlohmann::json campaign_json() {
  return nlohmann::json::parse(R"({
    "name": "t", "runs": 3, "seed": 7,
    "problems": [{"label": "sphere5", "problem": "sphere", "options": {"dim": 5}}],
    "pipelines": [{"label": "PSO", "solver": "pso", "options": {"iterations": 30}},
                  {"label": "PSO-small", "solver": "pso", "options": {"iterations": 20}}]})");
}

std::string usage_message(const nlohmann::json& json) {
  try {
    campaign_from_json(json, "c.json");
  } catch (const Error& e) {
    EXPECT_TRUE(e.is_usage());
    return e.what();
  }
  ADD_FAILURE() << "no error for " << json.dump();
  return {};
}

TEST(CampaignSeeds, DerivedFromMasterAndLabelsOnly) {
  const Campaign campaign = campaign_from_json(campaign_json(), "c.json");
  const RunKey key{0, 1, 2};
  EXPECT_EQ(campaign.seed_of(key), derive_seed(7, {"sphere5", "PSO-small"}, 2));
  // Pinned: results files written today must keep their seeds tomorrow.
  EXPECT_EQ(campaign.seed_of({0, 0, 0}), 8779549256711800045ULL);

  // Removing, reordering or adding pipelines never changes another pipeline's seeds.
  auto changed = campaign_json();
  changed["pipelines"].erase(0);
  changed["pipelines"].push_back({{"label", "PSO-big"}, {"solver", "pso"}});
  const Campaign other = campaign_from_json(changed, "c.json");
  ASSERT_EQ(other.pipelines[0].label, "PSO-small");
  EXPECT_EQ(other.seed_of({0, 0, 2}), campaign.seed_of(key));
  // Seeds differ between runs and pipelines.
  EXPECT_NE(campaign.seed_of({0, 0, 0}), campaign.seed_of({0, 0, 1}));
  EXPECT_NE(campaign.seed_of({0, 0, 0}), campaign.seed_of({0, 1, 0}));
}

TEST(CampaignSpec, RunsInFixedOrderAndHashIgnoresRunCount) {
  const Campaign campaign = campaign_from_json(campaign_json(), "c.json");
  const auto runs = campaign.all_runs();
  ASSERT_EQ(runs.size(), 6u);
  EXPECT_EQ(runs[4].pipeline, 1u);
  EXPECT_EQ(runs[4].run, 1);
  auto more = campaign_json();
  more["runs"] = 10;
  EXPECT_EQ(campaign_from_json(more, "c.json").hash(), campaign.hash());
  more["seed"] = 8;
  EXPECT_NE(campaign_from_json(more, "c.json").hash(), campaign.hash());
}

TEST(CampaignSpec, MultiStageOptionsPerStageOrAsStages) {
  auto json = campaign_json();
  json["pipelines"] = nlohmann::json::parse(R"([
      {"label": "A", "solver": "pso -> pso", "options": [{"iterations": 5}, {}]},
      {"label": "B", "stages": [{"solver": "pso", "options": {"iterations": 5}},
                                {"solver": "pso", "budget": {"evaluations": 100}}],
       "budget": {"seconds": 10}}])");
  const Campaign campaign = campaign_from_json(json, "c.json");
  EXPECT_EQ(campaign.pipelines[0].spec.stages[0].options["iterations"], 5);
  EXPECT_TRUE(campaign.pipelines[0].spec.stages[1].options.empty());
  EXPECT_EQ(*campaign.pipelines[1].spec.stages[1].budget.evaluations, 100);
  EXPECT_DOUBLE_EQ(*campaign.pipelines[1].spec.budget.seconds, 10.0);
}

TEST(CampaignSpec, TimeCostIsOffUnlessTheFileTurnsItOn) {
  EXPECT_FALSE(campaign_from_json(campaign_json(), "c.json").time_cost);
  auto json = campaign_json();
  json["time_cost"] = true;
  EXPECT_TRUE(campaign_from_json(json, "c.json").time_cost);
  json["time_cost"] = "yes";
  EXPECT_NE(usage_message(json).find("c.json: \"time_cost\" must be true or false, got \"yes\""),
            std::string::npos)
      << usage_message(json);
}

TEST(CampaignSpec, BadFilesAreUsageErrorsNamingTheKey) {
  auto json = campaign_json();
  json["pipelines"][0]["solver"] = "pso -> pso";
  EXPECT_NE(usage_message(json).find("must be an array of 2 objects"), std::string::npos);
  json = campaign_json();
  json["pipelines"][1]["label"] = "PSO";
  EXPECT_NE(usage_message(json).find("pipelines[1]: duplicate label \"PSO\""), std::string::npos);
  json = campaign_json();
  json["problem"] = json["problems"];
  EXPECT_NE(usage_message(json).find("unknown key \"problem\""), std::string::npos);
  json = campaign_json();
  json["runs"] = 0;
  EXPECT_NE(usage_message(json).find("\"runs\" must be an integer in [1, 100000], got 0"),
            std::string::npos);
  json["runs"] = 1000000000;
  EXPECT_NE(usage_message(json).find("\"runs\" must be an integer in [1, 100000]"),
            std::string::npos);
  json["runs"] = 100000;  // within the per-cell limit, but the cells multiply it
  json["problems"].push_back(json["problems"][0]);
  json["problems"].back()["label"] = "second";
  json["pipelines"].push_back(json["pipelines"][0]);
  json["pipelines"].back()["label"] = "third";
  for (int i = 0; i < 8; ++i) {
    json["pipelines"].push_back(json["pipelines"][0]);
    json["pipelines"].back()["label"] = "extra" + std::to_string(i);
  }
  EXPECT_NE(usage_message(json).find("runs, more than the limit of 1000000 per campaign"),
            std::string::npos)
      << usage_message(json);
  json = campaign_json();
  json["pipelines"][0]["stages"] = nlohmann::json::array({"pso"});
  EXPECT_NE(usage_message(json).find("exactly one of \"solver\""), std::string::npos);
}

TEST(CampaignSpec, DescriptionIsOneParagraphOutsideTheHash) {
  auto json = campaign_json();
  const Campaign plain = campaign_from_json(json, "c.json");
  EXPECT_TRUE(plain.description.empty());
  json["description"] = "Two swarms on a bowl.";
  const Campaign described = campaign_from_json(json, "c.json");
  EXPECT_EQ(described.description, "Two swarms on a bowl.");
  EXPECT_EQ(described.hash(), plain.hash());
  EXPECT_NO_THROW(check_resumable(campaign_json(), json, "dir"));
  json["description"] = 3;
  EXPECT_NE(usage_message(json).find("\"description\" must be a non-empty string"),
            std::string::npos);
  json["description"] = "One line.\nAnother.";
  EXPECT_NE(usage_message(json).find("\"description\" must be one paragraph"), std::string::npos);
}

TEST(CampaignDiff, NamesEveryChangedLeaf) {
  auto before = campaign_json(), after = campaign_json();
  after["pipelines"][1]["options"]["iterations"] = 25;
  after["problems"][0].erase("options");
  const auto changes = json_differences(before, after);
  ASSERT_EQ(changes.size(), 2u);
  EXPECT_EQ(changes[0], "pipelines[1].options.iterations: 20 \u2192 25");
  EXPECT_EQ(changes[1], "problems[0].options: {\"dim\":5} \u2192 (absent)");
  EXPECT_TRUE(json_differences(before, before).empty());
}

TEST(CampaignDiff, OnlyMoreRunsMayBeResumed) {
  auto stored = campaign_json(), current = campaign_json();
  current["runs"] = 5;
  EXPECT_NO_THROW(check_resumable(stored, current, "dir"));
  EXPECT_THROW(check_resumable(current, stored, "dir"), Error);  // fewer runs
  current["pipelines"][0]["options"]["iterations"] = 31;
  try {
    check_resumable(stored, current, "dir");
    FAIL() << "a changed option was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("pipelines[0].options.iterations: 30 \u2192 31"),
              std::string::npos);
    EXPECT_EQ(std::string(e.what()).find("runs:"), std::string::npos)
        << "the allowed change is not listed";
  }
}

}  // namespace
}  // namespace columba::campaign
