// Budgets: the JSON form (every key, nulls, refusals with their messages), the round trip, and
// tightening a stage's budget by the pipeline's.

#include "columba/budget.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework_test_support.hpp"

namespace columba {
namespace {

using ::testing::HasSubstr;

std::string refusal(const nlohmann::json& json) {
  const Error e = test::expect_error([&] { budget_from_json(json, "run.json"); });
  EXPECT_TRUE(e.is_usage()) << e.what();
  return e.what();
}

TEST(Budget, ParsesEveryKind) {
  const Budget b = budget_from_json(
      {{"evaluations", 1000}, {"iterations", 50}, {"seconds", 2.5}, {"target", -3}}, "run.json");
  EXPECT_EQ(b.evaluations, 1000);
  EXPECT_EQ(b.iterations, 50);
  EXPECT_EQ(b.seconds, 2.5);
  EXPECT_EQ(b.target, -3.0);
  EXPECT_FALSE(b.empty());
}

TEST(Budget, NullAndMissingMeanUnlimited) {
  EXPECT_TRUE(budget_from_json(nullptr, "run.json").empty());
  EXPECT_TRUE(budget_from_json(nlohmann::json::object(), "run.json").empty());
  const Budget b = budget_from_json({{"evaluations", nullptr}, {"seconds", 1}}, "run.json");
  EXPECT_FALSE(b.evaluations.has_value());
  EXPECT_EQ(b.seconds, 1.0);
}

TEST(Budget, UnknownKeyNamesTheFileAndTheValidKeys) {
  EXPECT_EQ(refusal({{"evals", 10}}),
            "run.json: unknown budget key \"evals\"; valid keys: evaluations, iterations, "
            "seconds, target");
}

TEST(Budget, CountsMustBePositiveIntegers) {
  EXPECT_EQ(refusal({{"evaluations", 0}}),
            "run.json: budget.evaluations must be a positive integer, got 0");
  EXPECT_THAT(refusal({{"evaluations", -5}}), HasSubstr("budget.evaluations must be a positive"));
  EXPECT_THAT(refusal({{"evaluations", 1.5}}), HasSubstr("got 1.5"));
  EXPECT_THAT(refusal({{"iterations", "100"}}),
              HasSubstr("budget.iterations must be a positive integer, got \"100\""));
}

TEST(Budget, SecondsMustBePositiveAndTargetFinite) {
  EXPECT_EQ(refusal({{"seconds", 0}}), "run.json: budget.seconds must be a positive number, got 0");
  EXPECT_THAT(refusal({{"seconds", -1.0}}), HasSubstr("budget.seconds must be a positive number"));
  EXPECT_THAT(refusal({{"seconds", "10"}}), HasSubstr("budget.seconds"));
  EXPECT_THAT(refusal({{"target", "low"}}), HasSubstr("budget.target must be a finite number"));
}

TEST(Budget, MustBeAnObject) {
  EXPECT_THAT(refusal(nlohmann::json::array({1})),
              HasSubstr("run.json: \"budget\" must be an object"));
}

TEST(Budget, RoundTripsThroughJson) {
  Budget b;
  b.evaluations = 200000;
  b.target = 1e-8;
  const nlohmann::json json = to_json(b);
  EXPECT_TRUE(json["iterations"].is_null());
  EXPECT_TRUE(json["seconds"].is_null());
  const Budget back = budget_from_json(json, "run.json");
  EXPECT_EQ(back.evaluations, b.evaluations);
  EXPECT_EQ(back.target, b.target);
  EXPECT_FALSE(back.iterations || back.seconds);
}

TEST(Budget, TightenedByTakesTheSmallerLimitAndTheOwnTarget) {
  Budget stage;
  stage.evaluations = 500;
  stage.seconds = 10.0;
  stage.target = 1e-3;
  Budget pipeline;
  pipeline.evaluations = 300;
  pipeline.iterations = 20;
  pipeline.seconds = 30.0;
  pipeline.target = 1e-6;
  const Budget b = stage.tightened_by(pipeline);
  EXPECT_EQ(b.evaluations, 300);
  EXPECT_EQ(b.iterations, 20);
  EXPECT_EQ(b.seconds, 10.0);
  EXPECT_EQ(b.target, 1e-3);
  EXPECT_EQ(Budget{}.tightened_by(pipeline).target, 1e-6);
  EXPECT_TRUE(Budget{}.tightened_by(Budget{}).empty());
}

}  // namespace
}  // namespace columba
