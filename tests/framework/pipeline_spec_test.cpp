// Pipeline specifications: the "a -> b" text form, the JSON form with per-stage options and
// budgets, their refusals, and how command-line KEY=VALUE options reach the stages.

#include "columba/pipeline_spec.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "framework_test_support.hpp"

namespace columba {
namespace {

using ::testing::HasSubstr;

std::vector<std::string> solvers(const PipelineSpec& spec) {
  std::vector<std::string> names;
  for (const auto& stage : spec.stages) names.push_back(stage.solver);
  return names;
}

TEST(ParsePipeline, SplitsAtArrowsWithOrWithoutSpaces) {
  using Names = std::vector<std::string>;
  EXPECT_EQ(solvers(parse_pipeline("pso")), Names{"pso"});
  EXPECT_EQ(solvers(parse_pipeline("aoqpio -> nlopt:LN_BOBYQA -> ceres:lm")),
            (Names{"aoqpio", "nlopt:LN_BOBYQA", "ceres:lm"}));
  EXPECT_EQ(solvers(parse_pipeline("  a->b  ->\tc ")), (Names{"a", "b", "c"}));
  const PipelineSpec spec = parse_pipeline("a->b");
  EXPECT_EQ(spec.text(), "a -> b");
  EXPECT_TRUE(spec.budget.empty());
  EXPECT_EQ(spec.stages[1].options, nlohmann::json::object());
}

TEST(ParsePipeline, AnEmptyStageIsAUsageErrorQuotingThePipeline) {
  for (const std::string text : {"", "  ", "pso ->", "-> pso", "pso -> -> ceres:lm"}) {
    const Error e = test::expect_error([&] { parse_pipeline(text); });
    EXPECT_TRUE(e.is_usage()) << text;
    EXPECT_EQ(std::string(e.what()), "pipeline '" + text + "' has an empty stage");
  }
}

TEST(ParsePipeline, AStageCarriesItsBudgetAndStartsInBrackets) {
  const PipelineSpec spec =
      parse_pipeline("lattice[seconds=0.3] -> nlopt:LD_SLSQP[ evaluations=5000, starts=4 ] -> b");
  EXPECT_EQ(solvers(spec), (std::vector<std::string>{"lattice", "nlopt:LD_SLSQP", "b"}));
  EXPECT_EQ(spec.text(), "lattice -> nlopt:LD_SLSQP -> b");
  EXPECT_EQ(spec.stages[0].budget.seconds, 0.3);
  EXPECT_FALSE(spec.stages[0].budget.evaluations.has_value());
  EXPECT_EQ(spec.stages[1].budget.evaluations, 5000);
  EXPECT_EQ(spec.stages[1].starts, 4);
  EXPECT_TRUE(spec.stages[2].budget.empty());
  EXPECT_EQ(spec.stages[2].starts, 1);
}

TEST(ParsePipeline, AStageMayStartFromAnEarlierStage) {
  const PipelineSpec spec = parse_pipeline("a -> b[starts=4] -> c[starts=4,from=1]");
  EXPECT_EQ(spec.stages[1].from, 0);
  EXPECT_EQ(spec.stages[2].from, 1);
  EXPECT_EQ(pipeline_from_json(to_json(spec), "p.json").stages[2].from, 1);
  for (const std::string text : {"a[from=1]", "a -> b[from=2]", "a -> b[from=0]"}) {
    const Error e = test::expect_error([&] { parse_pipeline(text); });
    EXPECT_TRUE(e.is_usage()) << text;
    EXPECT_THAT(e.what(), HasSubstr("\"from\"")) << text;
  }
  PipelineSpec two = parse_pipeline("a -> b");
  const Error e = test::expect_error([&] { apply_stage_options(two, {{"2.from", "2"}}); });
  EXPECT_THAT(e.what(), HasSubstr("stage 2 ('b'): \"from\" must name an earlier stage (1 to 1)"));
  apply_stage_options(two, {{"2.from", "1"}});
  EXPECT_EQ(two.stages[1].from, 1);
}

TEST(ParsePipeline, BadStageSettingsAreUsageErrorsNamingTheStageAndTheKeys) {
  const auto message = [](const std::string& text) {
    const Error e = test::expect_error([&] { parse_pipeline(text); });
    EXPECT_TRUE(e.is_usage()) << text;
    return std::string(e.what());
  };
  EXPECT_THAT(message("pso[time=1] -> b"),
              HasSubstr("pipeline 'pso[time=1] -> b': stage 'pso': 'time=1' is not KEY=NUMBER "
                        "with KEY one of evaluations, iterations, seconds, target, starts, from"));
  EXPECT_THAT(message("pso[seconds=fast]"), HasSubstr("'seconds=fast' is not KEY=NUMBER"));
  EXPECT_THAT(message("pso[seconds]"), HasSubstr("'seconds' is not KEY=NUMBER"));
  EXPECT_THAT(message("pso[seconds=-1]"), HasSubstr("budget.seconds must be a positive number"));
  EXPECT_THAT(message("pso[starts=0]"), HasSubstr("\"starts\" must be an integer in [1, 1000]"));
  for (const std::string text : {"pso[seconds=1", "pso]", "[seconds=1]", "pso[a=1][b=2]"})
    EXPECT_THAT(message(text), HasSubstr("write its settings once, after the solver name: "
                                         "NAME[KEY=VALUE,...]"))
        << text;
}

TEST(PipelineFromJson, ReadsStagesWithTheirOptionsAndBudgets) {
  const nlohmann::json json = {
      {"stages",
       {{{"solver", "aoqpio"}, {"options", {{"Nc1", 150}}}},
        {{"solver", "nlopt:LN_BOBYQA"}, {"budget", {{"evaluations", 2000}}}},
        "ceres:lm"}},
      {"budget", {{"seconds", 10}}}};
  const PipelineSpec spec = pipeline_from_json(json, "p.json");
  ASSERT_EQ(spec.stages.size(), 3u);
  EXPECT_EQ(spec.text(), "aoqpio -> nlopt:LN_BOBYQA -> ceres:lm");
  EXPECT_EQ(spec.stages[0].options, (nlohmann::json{{"Nc1", 150}}));
  EXPECT_TRUE(spec.stages[0].budget.empty());
  EXPECT_EQ(spec.stages[1].budget.evaluations, 2000);
  EXPECT_EQ(spec.stages[2].options, nlohmann::json::object());
  EXPECT_EQ(spec.budget.seconds, 10.0);
}

TEST(PipelineFromJson, AcceptsABareArrayOfStages) {
  const PipelineSpec spec =
      pipeline_from_json(nlohmann::json::array({"pso", {{"solver", "b"}}}), "p.json");
  EXPECT_EQ(spec.text(), "pso -> b");
  EXPECT_TRUE(spec.budget.empty());
}

TEST(PipelineFromJson, RoundTripsThroughToJson) {
  PipelineSpec spec = parse_pipeline("pso -> far_corner");
  spec.stages[0].options = {{"population", 20}};
  spec.stages[1].budget.iterations = 3;
  spec.budget.evaluations = 5000;
  const PipelineSpec back = pipeline_from_json(to_json(spec), "p.json");
  EXPECT_EQ(to_json(back), to_json(spec));
  EXPECT_EQ(back.stages[1].budget.iterations, 3);
}

std::string refusal(const nlohmann::json& json) {
  const Error e = test::expect_error([&] { pipeline_from_json(json, "p.json"); });
  EXPECT_TRUE(e.is_usage()) << e.what();
  return e.what();
}

TEST(PipelineFromJson, RefusalsNameTheFileAndTheValidKeys) {
  EXPECT_EQ(refusal({{"stages", {"pso"}}, {"stage", 1}}),
            "p.json: unknown pipeline key \"stage\"; valid keys: stages, budget");
  EXPECT_EQ(refusal({{"budget", {{"seconds", 1}}}}), "p.json: missing key \"stages\"");
  EXPECT_EQ(refusal({{"stages", nlohmann::json::array()}}),
            "p.json: \"stages\" must be a non-empty array");
  EXPECT_THAT(refusal({{"stages", "pso"}}), HasSubstr("\"stages\" must be a non-empty array"));
  EXPECT_EQ(
      refusal({{"stages", {{{"solver", "pso"}, {"option", {}}}}}}),
      "p.json: unknown stage key \"option\"; valid keys: solver, options, budget, starts, from");
  EXPECT_THAT(
      refusal({{"stages", {{{"options", {}}}}}}),
      HasSubstr("p.json: a stage must be a solver name or an object with a \"solver\" key"));
  EXPECT_THAT(refusal({{"stages", {42}}}), HasSubstr("a stage must be a solver name"));
  EXPECT_EQ(refusal({{"stages", {{{"solver", "pso"}, {"options", {1, 2}}}}}}),
            "p.json: stage \"options\" must be an object");
  EXPECT_THAT(refusal({{"stages", {"pso"}}, {"budget", {{"evals", 1}}}}),
              HasSubstr("p.json: unknown budget key \"evals\""));
}

TEST(PipelineFromJson, AStageBudgetErrorNamesTheStage) {
  const std::string message =
      refusal({{"stages", {{{"solver", "pso"}, {"budget", {{"evaluations", -1}}}}}}});
  EXPECT_THAT(message, HasSubstr("budget.evaluations must be a positive integer"));
  EXPECT_THAT(message, HasSubstr("stage 'pso'"));
}

TEST(ApplyStageOptions, OneStageTakesEveryKeyAsIs) {
  PipelineSpec spec = parse_pipeline("pso");
  apply_stage_options(spec, {{"population", "20"}, {"w", "0.5"}});
  EXPECT_EQ(spec.stages[0].options, (nlohmann::json{{"population", "20"}, {"w", "0.5"}}));
}

TEST(ApplyStageOptions, SeveralStagesAreAddressedByIndexOrName) {
  PipelineSpec spec = parse_pipeline("pso -> nlopt:LN_BOBYQA -> ceres:lm");
  spec.stages[0].options = {{"population", 20}};
  apply_stage_options(spec, {{"1.iterations", "5"},
                             {"nlopt:LN_BOBYQA.xtol_rel", "1e-6"},
                             {"3.max_iterations", "50"},
                             {"ceres:lm.function_tolerance", "1e-9"}});
  EXPECT_EQ(spec.stages[0].options, (nlohmann::json{{"population", 20}, {"iterations", "5"}}));
  EXPECT_EQ(spec.stages[1].options, (nlohmann::json{{"xtol_rel", "1e-6"}}));
  EXPECT_EQ(spec.stages[2].options,
            (nlohmann::json{{"max_iterations", "50"}, {"function_tolerance", "1e-9"}}));
}

TEST(ApplyStageOptions, AKeyWithoutStageInALongerPipelineIsAUsageErrorWithAnExample) {
  PipelineSpec spec = parse_pipeline("pso -> ceres:lm");
  const Error e = test::expect_error([&] { apply_stage_options(spec, {{"population", "5"}}); });
  EXPECT_TRUE(e.is_usage());
  EXPECT_EQ(std::string(e.what()),
            "--solver-opt population: the pipeline 'pso -> ceres:lm' has several stages; name "
            "the stage, e.g. 1.population or pso.population");
}

TEST(ApplyStageOptions, AnUnknownStageIsAUsageError) {
  for (const char* key : {"3.population", "0.population", "aoqpio.population"}) {
    PipelineSpec spec = parse_pipeline("pso -> ceres:lm");
    const Error e = test::expect_error([&] { apply_stage_options(spec, {{key, "5"}}); });
    EXPECT_TRUE(e.is_usage()) << key;
    EXPECT_THAT(e.what(),
                HasSubstr("in pipeline 'pso -> ceres:lm' (use a 1-based index or a solver name)"));
  }
}

}  // namespace
}  // namespace columba
