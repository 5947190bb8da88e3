// run_pipeline: stages start from the previous best, the result is never worse than a stage's
// input, accounting adds up, stage seeds follow the documented derivation, and budgets (the
// stage's, the pipeline's and the run's) bound every stage.

#include "columba/pipeline_run.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "columba/random.hpp"
#include "framework_test_support.hpp"
#include "test_support.hpp"

namespace columba {
namespace {

using ::testing::HasSubstr;

const Registry& registry() { return test::registry_with_probes(); }

const Problem& sphere() {
  static const auto problem = registry().make_problem("sphere", {{"dim", 3}});
  return *problem;
}

PipelineSpec spec_of(const std::string& text, std::int64_t batch = 5, std::int64_t iterations = 4) {
  PipelineSpec spec = parse_pipeline(text);
  for (auto& stage : spec.stages)
    if (stage.solver == "random_search")
      stage.options = {{"batch", batch}, {"iterations", iterations}};
  return spec;
}

PipelineResult run(const PipelineSpec& spec, const Budget& budget = {}, std::uint64_t seed = 9,
                   std::vector<Observer*> observers = {}) {
  RunSettings settings;
  settings.seed = seed;
  settings.budget = budget;
  settings.observers = std::move(observers);
  return run_pipeline(registry(), sphere(), spec, settings);
}

TEST(RunPipeline, OneStageIsExactlyAPlainRun) {
  const PipelineResult out = run(spec_of("random_search"));
  const auto solver = registry().make_solver("random_search", {{"batch", 5}, {"iterations", 4}});
  RunSettings settings;
  settings.seed = 9;
  const Result plain = run_solver(sphere(), *solver, {}, settings);
  EXPECT_EQ(out.result.best_x, plain.best_x);
  EXPECT_EQ(out.result.best_cost, plain.best_cost);
  EXPECT_EQ(out.result.evaluations, plain.evaluations);
  EXPECT_EQ(out.result.stop_reason, plain.stop_reason);
  ASSERT_EQ(out.stages.size(), 1u);
  EXPECT_EQ(out.stages[0].cost_in, std::numeric_limits<double>::infinity());
  EXPECT_EQ(out.stages[0].version, "0.1.0");
  EXPECT_EQ(out.stages[0].options, (nlohmann::json{{"batch", 5}, {"iterations", 4}}));
  EXPECT_TRUE(out.result.trace[0].phase.empty());  // no stage labels in a one-stage run
}

TEST(RunPipeline, LaterStagesGetDerivedSeedsAndStartFromTheBestSoFar) {
  const PipelineResult out = run(spec_of("random_search -> random_search"));
  ASSERT_EQ(out.stages.size(), 2u);
  const auto solver = registry().make_solver("random_search", {{"batch", 5}, {"iterations", 4}});
  RunSettings first;
  first.seed = 9;
  const Result one = run_solver(sphere(), *solver, {}, first);
  RunSettings second;
  second.seed = derive_seed(9, {"stage"}, 1);
  const Result two = run_solver(sphere(), *solver, {one.best_x}, second);
  EXPECT_EQ(out.stages[0].cost_out, one.best_cost);
  EXPECT_EQ(out.stages[1].cost_in, one.best_cost);
  EXPECT_EQ(out.stages[1].cost_out, two.best_cost);
  EXPECT_EQ(out.stages[1].evaluations, 21);  // the start, then 4 batches of 5
  EXPECT_EQ(out.result.best_cost, std::min(one.best_cost, two.best_cost));
}

TEST(RunPipeline, AStageFromAnEarlierStageStartsFromThatStagesResult) {
  const PipelineResult out =
      run(spec_of("random_search -> random_search -> random_search[from=1]"));
  ASSERT_EQ(out.stages.size(), 3u);
  const auto solver = registry().make_solver("random_search", {{"batch", 5}, {"iterations", 4}});
  RunSettings first;
  first.seed = 9;
  const Result one = run_solver(sphere(), *solver, {}, first);
  RunSettings third;
  third.seed = derive_seed(9, {"stage"}, 2);
  const Result three = run_solver(sphere(), *solver, {one.best_x}, third);
  // Stage 2 improved on stage 1, yet stage 3 refines stage 1's point; the best of all is kept.
  ASSERT_LT(out.stages[1].cost_out, out.stages[0].cost_out);
  EXPECT_EQ(out.stages[2].cost_out, three.best_cost);
  EXPECT_EQ(out.result.best_cost,
            std::min({out.stages[0].cost_out, out.stages[1].cost_out, three.best_cost}));
}

TEST(RunPipeline, TheFirstStageStartsFromGivenPointsAsALaterStageWould) {
  const Vector start = Vector::Constant(3, 0.25);
  RunSettings settings;
  settings.seed = 9;
  const PipelineResult out =
      run_pipeline(registry(), sphere(), spec_of("random_search"), settings, {start});
  const auto solver = registry().make_solver("random_search", {{"batch", 5}, {"iterations", 4}});
  const Result plain = run_solver(sphere(), *solver, {start}, settings);
  EXPECT_EQ(out.result.best_x, plain.best_x);
  EXPECT_EQ(out.result.evaluations, 21);  // the start, then 4 batches of 5
  EXPECT_LE(out.result.best_cost, sphere().evaluate(start));
  EXPECT_EQ(out.stages[0].cost_in, std::numeric_limits<double>::infinity());  // not evaluated
  const PipelineResult cold =
      run_pipeline(registry(), sphere(), spec_of("random_search"), settings, {});
  EXPECT_EQ(cold.result.best_x, run(spec_of("random_search")).result.best_x);
}

TEST(RunPipeline, AStageThatMakesThingsWorseIsRecordedButItsPointIsNotKept) {
  const PipelineResult out = run(spec_of("random_search -> far_corner"));
  ASSERT_EQ(out.stages.size(), 2u);
  const StageResult& worse = out.stages[1];
  EXPECT_EQ(worse.solver, "far_corner");
  EXPECT_GT(worse.cost_out, worse.cost_in);
  EXPECT_EQ(worse.stop_reason, StopReason::converged);
  EXPECT_EQ(out.result.best_cost, out.stages[0].cost_out);
  EXPECT_DOUBLE_EQ(out.result.best_x.squaredNorm(), out.result.best_cost);
  EXPECT_LT(out.result.best_x.cwiseAbs().maxCoeff(), 5.12);  // not the corner
  EXPECT_EQ(out.result.trace.back().best_cost, out.result.best_cost);
}

TEST(RunPipeline, AccountingAddsUpOverTheStages) {
  const PipelineResult out = run(spec_of("random_search -> far_corner -> random_search", 5, 3));
  ASSERT_EQ(out.stages.size(), 3u);
  std::int64_t evaluations = 0, iterations = 0;
  for (const auto& stage : out.stages) {
    evaluations += stage.evaluations;
    iterations += stage.iterations;
  }
  EXPECT_EQ(out.result.evaluations, evaluations);
  EXPECT_EQ(out.result.iterations, iterations);
  EXPECT_EQ(evaluations, 15 + 1 + 16);
  const auto& trace = out.result.trace;
  ASSERT_EQ(static_cast<std::int64_t>(trace.size()), iterations);
  for (std::size_t t = 0; t < trace.size(); ++t) {
    EXPECT_EQ(trace[t].iteration, static_cast<std::int64_t>(t) + 1);
    if (t > 0) {
      EXPECT_GT(trace[t].evaluations, trace[t - 1].evaluations);
      EXPECT_LE(trace[t].best_cost, trace[t - 1].best_cost);  // the best so far, over stages
    }
  }
  EXPECT_EQ(trace.back().evaluations, evaluations);
  EXPECT_EQ(trace[3].phase, "far_corner");
  EXPECT_EQ(trace[0].phase, "random_search");
  EXPECT_GE(out.result.seconds, out.stages[0].seconds);
}

TEST(RunPipeline, TheRunsEvaluationBudgetIsThePipelinesTotal) {
  Budget budget;
  budget.evaluations = 37;
  const PipelineResult out = run(spec_of("random_search -> random_search", 10, 100), budget);
  EXPECT_EQ(out.result.evaluations, 37);
  EXPECT_EQ(out.result.stop_reason, StopReason::evaluations);
}

TEST(RunPipeline, AStageBudgetBoundsThatStageOnly) {
  PipelineSpec spec = spec_of("random_search -> random_search", 10, 3);
  spec.stages[0].options["iterations"] = 100;
  spec.stages[0].budget.evaluations = 25;
  const PipelineResult out = run(spec);
  ASSERT_EQ(out.stages.size(), 2u);
  EXPECT_EQ(out.stages[0].evaluations, 25);
  EXPECT_EQ(out.stages[0].stop_reason, StopReason::evaluations);
  EXPECT_EQ(out.stages[1].evaluations, 31);
  EXPECT_EQ(out.stages[1].stop_reason, StopReason::finished);
}

TEST(RunPipeline, ThePipelinesOwnBudgetIsTightenedByTheRuns) {
  PipelineSpec spec = spec_of("random_search -> random_search", 10, 100);
  spec.budget.evaluations = 60;
  Budget tighter;
  tighter.evaluations = 45;
  EXPECT_EQ(run(spec).result.evaluations, 60);
  EXPECT_EQ(run(spec, tighter).result.evaluations, 45);
}

TEST(RunPipeline, TheIterationBudgetAppliesToEachStage) {
  Budget budget;
  budget.iterations = 2;
  const PipelineResult out = run(spec_of("random_search -> random_search", 5, 100), budget);
  ASSERT_EQ(out.stages.size(), 2u);
  EXPECT_EQ(out.stages[0].iterations, 2) << "the run's iteration budget never reached stage 1";
  EXPECT_EQ(out.stages[0].stop_reason, StopReason::iterations);
  EXPECT_EQ(out.stages[1].iterations, 2);
  EXPECT_EQ(out.result.iterations, 4);
}

TEST(RunPipeline, ReachingTheTargetEndsThePipeline) {
  Budget budget;
  budget.target = 30.0;  // random points in [-5.12, 5.12]^3 reach this in a batch or two
  const PipelineResult out = run(spec_of("random_search -> far_corner", 10, 100), budget);
  ASSERT_EQ(out.stages.size(), 2u);  // the second is listed, marked not run
  EXPECT_TRUE(out.stages[0].not_run.empty());
  EXPECT_EQ(out.stages[1].not_run, "the target cost was reached before it");
  EXPECT_EQ(out.stages[1].evaluations, 0);
  EXPECT_EQ(out.stages[1].cost_out, out.stages[1].cost_in);
  EXPECT_EQ(to_json(out.stages[1])["not_run"], "the target cost was reached before it");
  EXPECT_FALSE(to_json(out.stages[0]).contains("not_run"));
  EXPECT_EQ(out.result.stop_reason, StopReason::target);
  EXPECT_LE(out.result.best_cost, 30.0);
}

TEST(RunPipeline, AStageWithNoBudgetLeftIsListedAsNotRun) {
  Budget budget;
  budget.evaluations = 30;  // the first stage's 100 iterations of 10 spend all of it
  const PipelineResult out = run(spec_of("random_search -> far_corner", 10, 100), budget);
  ASSERT_EQ(out.stages.size(), 2u);
  EXPECT_EQ(out.stages[0].evaluations, 30);
  EXPECT_EQ(out.stages[1].not_run,
            "no evaluations left: the stages before it spent all 30 of the budget");
  EXPECT_EQ(out.stages[1].stop_reason, StopReason::evaluations);
  EXPECT_EQ(out.stages[1].evaluations, 0);
  EXPECT_EQ(out.result.evaluations, 30);
}

TEST(StageBudget, WallTimeIsSharedSoThatNoStageIsStarved) {
  Budget left;
  left.seconds = 1.0;
  left.evaluations = 600;
  const PipelineSpec two = parse_pipeline("a -> b");
  EXPECT_EQ(stage_budget(two, 0, left).seconds, 0.5);
  EXPECT_EQ(stage_budget(two, 0, left).evaluations, 600);  // evaluations are not shared out
  EXPECT_EQ(stage_budget(two, 1, left).seconds, 1.0);      // the last stage gets what is left
  EXPECT_EQ(stage_budget(parse_pipeline("a"), 0, left).seconds, 1.0);
  EXPECT_DOUBLE_EQ(*stage_budget(parse_pipeline("a -> b -> c"), 0, left).seconds, 1.0 / 3);
  // Own seconds are set aside for their stage, and kept by it.
  const PipelineSpec reserved = parse_pipeline("a -> b[seconds=0.2]");
  EXPECT_DOUBLE_EQ(*stage_budget(reserved, 0, left).seconds, 0.8);
  EXPECT_EQ(stage_budget(reserved, 1, left).seconds, 0.2);
  EXPECT_EQ(stage_budget(parse_pipeline("a[seconds=0.3] -> b"), 0, left).seconds, 0.3);
  // Later stages asking for more than is left: every stage left gets an equal share.
  EXPECT_EQ(stage_budget(parse_pipeline("a -> b[seconds=5]"), 0, left).seconds, 0.5);
  // Without a wall-time budget nothing is shared out.
  Budget evaluations_only;
  evaluations_only.evaluations = 600;
  EXPECT_FALSE(stage_budget(two, 0, evaluations_only).seconds.has_value());
}

TEST(RunPipeline, AStageThatWouldRunToTheDeadlineLeavesTheNextItsShare) {
  // The first stage's iterations would take far longer than the whole second (in batches large
  // enough that its trace stays short).
  PipelineSpec spec = spec_of("random_search -> random_search", 10, 5);
  spec.stages[0].options = {{"batch", 2000}, {"iterations", 100000000}};
  Budget budget;
  budget.seconds = 0.2 * test::kWallTimeScale;
  const PipelineResult out = run(spec, budget);
  ASSERT_EQ(out.stages.size(), 2u);
  EXPECT_EQ(out.stages[0].stop_reason, StopReason::seconds);
  EXPECT_LT(out.stages[0].seconds, 0.75 * *budget.seconds);
  EXPECT_TRUE(out.stages[1].not_run.empty())
      << out.stages[1].not_run << " (the first stage took " << out.stages[0].seconds << " s)";
  EXPECT_EQ(out.stages[1].evaluations, 51);  // the start, then 5 batches of 10
}

class StartRecorder final : public Observer {
 public:
  void on_start(const Problem&, const std::string&) override { ++starts; }
  int starts = 0;
};

TEST(RunPipeline, EverySolverIsMadeAndCheckedBeforeTheFirstStage) {
  StartRecorder recorder;
  const Error unknown =
      test::expect_error([&] { run(spec_of("random_search -> nosuch"), {}, 1, {&recorder}); });
  EXPECT_TRUE(unknown.is_usage());
  EXPECT_THAT(unknown.what(), HasSubstr("unknown solver 'nosuch'"));
  const Error local =
      test::expect_error([&] { run(spec_of("far_corner -> random_search"), {}, 1, {&recorder}); });
  EXPECT_TRUE(local.is_usage());
  EXPECT_THAT(local.what(), HasSubstr("solver 'far_corner' is a local method"));
  const Error options = test::expect_error([&] {
    PipelineSpec spec = spec_of("random_search -> random_search");
    spec.stages[1].options["batch"] = 0;
    run(spec, {}, 1, {&recorder});
  });
  EXPECT_THAT(options.what(), HasSubstr("solver 'random_search': option 'batch' must be in"));
  EXPECT_EQ(recorder.starts, 0);
  EXPECT_THAT(test::expect_error([] { run(PipelineSpec{}); }).what(), HasSubstr("empty pipeline"));
}

TEST(RunPipeline, SameSeedSameResult) {
  const PipelineSpec spec = spec_of("random_search -> random_search -> far_corner");
  const PipelineResult a = run(spec, {}, 5), b = run(spec, {}, 5), c = run(spec, {}, 6);
  EXPECT_EQ(a.result.best_x, b.result.best_x);
  EXPECT_EQ(to_json(a.result.trace), to_json(b.result.trace));
  EXPECT_NE(a.result.best_x, c.result.best_x);
}

TEST(StageResult, ColdStartCostInIsNullInJson) {
  const PipelineResult out = run(spec_of("random_search -> far_corner"));
  const nlohmann::json first = to_json(out.stages[0]);
  EXPECT_TRUE(first["cost_in"].is_null());
  EXPECT_EQ(first["cost_out"], out.stages[0].cost_out);
  EXPECT_EQ(first["stop_reason"], "finished");
  EXPECT_EQ(to_json(out.stages[1])["stop_reason"], "converged");
  for (const char* key : {"solver", "version", "options", "evaluations", "iterations", "seconds"})
    EXPECT_TRUE(first.contains(key)) << key;
}

}  // namespace
}  // namespace columba
