// Multi-start polish: a swarm's result carries distinct candidates, and a local stage with
// `starts = k` refines k of them within its budget, records each, and keeps the best.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>

#include "columba/context.hpp"
#include "columba/error.hpp"
#include "columba/pipeline.hpp"
#include "test_support.hpp"

namespace columba::test {
namespace {

PipelineResult polish(int starts, std::optional<std::int64_t> evaluations = std::nullopt) {
  const auto problem = bundled_registry().make_problem("rastrigin", {{"dim", 4}});
  PipelineSpec spec = pipeline_from_json(
      {{"stages",
        {{{"solver", "pso"}, {"options", {{"population", 30}, {"iterations", 20}}}},
         {{"solver", "nlopt:LN_BOBYQA"}, {"starts", starts}}}}},
      "test");
  RunSettings settings;
  settings.seed = 3;
  settings.budget.evaluations = evaluations;
  return run_pipeline(bundled_registry(), *problem, spec, settings);
}

TEST(MultiStart, RefinesEachStartRecordsItAndKeepsTheBest) {
  const PipelineResult one = polish(1), four = polish(4);
  ASSERT_EQ(four.stages.size(), 2u);
  const StageResult& stage = four.stages[1];
  ASSERT_EQ(stage.starts.size(), 4u);
  std::int64_t evaluations = 0;
  double best = std::numeric_limits<double>::infinity();
  for (const StartResult& start : stage.starts) {
    evaluations += start.evaluations;
    best = std::min(best, start.cost_out);
    EXPECT_TRUE(std::isfinite(start.cost_in));
    EXPECT_LE(start.cost_out, start.cost_in);
  }
  EXPECT_EQ(stage.evaluations, evaluations);
  EXPECT_EQ(stage.cost_out, best);
  EXPECT_EQ(stage.starts.front().cost_in, four.stages[0].cost_out) << "start 1 is the best point";
  EXPECT_LE(four.result.best_cost, one.result.best_cost);
  EXPECT_EQ(one.stages[1].starts.size(), 1u);
  EXPECT_EQ(to_json(stage)["starts"].size(), 4u);
}

TEST(MultiStart, SharesTheBudgetBetweenTheStarts) {
  const PipelineResult out = polish(4, 1000);
  EXPECT_LE(out.result.evaluations, 1000);
  const StageResult& stage = out.stages[1];
  const std::int64_t left = 1000 - out.stages[0].evaluations;
  for (const StartResult& start : stage.starts) EXPECT_LE(start.evaluations, left / 4 + 1);
}

TEST(MultiStart, CandidatesAreDistinctAndRankedByCost) {
  const auto problem = bundled_registry().make_problem("rastrigin", {{"dim", 4}});
  auto swarm = bundled_registry().make_solver("pso", {{"population", 30}, {"iterations", 20}});
  RunSettings settings;
  settings.seed = 3;
  const Result result = run_solver(*problem, *swarm, {}, settings);
  ASSERT_GE(result.candidates.size(), 2u);
  ASSERT_EQ(result.candidates.size(), result.candidate_costs.size());
  const Vector width = problem->bounds().upper - problem->bounds().lower;
  const auto distance = [&](const Vector& a, const Vector& b) {
    return std::sqrt((a - b).cwiseQuotient(width).squaredNorm() / 4.0);
  };
  for (std::size_t i = 0; i < result.candidates.size(); ++i) {
    EXPECT_GE(distance(result.candidates[i], result.best_x), 0.01);
    EXPECT_GE(result.candidate_costs[i], result.best_cost);
    EXPECT_DOUBLE_EQ(result.candidate_costs[i], problem->evaluate(result.candidates[i]));
    if (i > 0) {
      EXPECT_GE(result.candidate_costs[i], result.candidate_costs[i - 1]);
    }
    for (std::size_t j = 0; j < i; ++j)
      EXPECT_GE(distance(result.candidates[i], result.candidates[j]), 0.01);
  }
}

TEST(MultiStart, StartsIsAStageSettingOnTheCommandLineAndInJson) {
  PipelineSpec spec = parse_pipeline("pso -> nlopt:LN_BOBYQA");
  apply_stage_options(spec, {{"2.starts", "8"}});
  EXPECT_EQ(spec.stages[1].starts, 8);
  EXPECT_TRUE(spec.stages[1].options.empty());
  EXPECT_THROW(apply_stage_options(spec, {{"2.starts", "0"}}), Error);
  EXPECT_THROW((void)pipeline_from_json({{"stages", {{{"solver", "pso"}, {"starts", "x"}}}}}, "t"),
               Error);
}

}  // namespace
}  // namespace columba::test
