// The generated scenario suite (problems/uav_path/suite): every scenario loads as uav_path
// (whose reader refuses a start or goal inside an obstacle) with a best known cost; and on a
// scenario whose cheapest lattice corridor is not the cheapest after the polish (scatter-07: the
// lattice's best flies over a hill, the polished best through a valley the lattice ranks lower),
// polishing several corridors beats polishing one.

#include <gtest/gtest.h>

#include <filesystem>
#include <vector>

#include "columba/pipeline.hpp"
#include "test_support.hpp"

namespace columba::test {
namespace {

std::filesystem::path suite_dir() {
  return source_dir() / "problems" / "uav_path" / "suite" / "scenarios";
}

std::shared_ptr<Problem> scenario(const std::string& name) {
  return bundled_registry().make_problem("uav_path",
                                         {{"scenario", (suite_dir() / (name + ".json")).string()}});
}

TEST(ScenarioSuite, HoldsThirtyTwoScenariosEachWithABestKnownCost) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(suite_dir()))
    if (entry.path().extension() == ".json") names.push_back(entry.path().stem().string());
  EXPECT_EQ(names.size(), 32u);
  for (const std::string& name : names) {
    const auto problem = scenario(name);
    ASSERT_TRUE(problem->best_known_cost().has_value()) << name;
    EXPECT_GT(*problem->best_known_cost(), 0.0) << name;
  }
}

// The recommended pipeline's stages, the polish refining the first `starts` corridors.
double polished(const Problem& problem, int starts) {
  PipelineSpec spec = parse_pipeline("lattice -> nlopt:LD_SLSQP");
  spec.stages[1].options = {{"constraints", "explicit"}, {"screen", 2}};
  spec.stages[1].starts = starts;
  return run_pipeline(bundled_registry(), problem, spec, RunSettings{}).result.best_cost;
}

TEST(ScenarioSuite, SeveralCorridorsPolishedFindTheValleyThatTheLatticesBestPathMisses) {
  const auto problem = scenario("scatter-07");
  const double one = polished(*problem, 1), four = polished(*problem, 4);
  EXPECT_LT(four, 0.95 * one);
  EXPECT_LT(four, 1.001 * *problem->best_known_cost());
}

// From the lattice's path on wall-07, SLSQP handed only the rows within 2 of active finds no step
// it accepts; the screen, doubled, lets it go on to the corridor's optimum (155.806).
TEST(ScenarioSuite, AScreenedPolishThatCannotLeaveItsStartWidensItsScreen) {
  const auto problem = scenario("wall-07");
  PipelineSpec spec = parse_pipeline("lattice -> nlopt:LD_SLSQP");
  spec.stages[0].options = {{"corridors", 1}, {"lateral_slope", 1.0}};
  spec.stages[1].options = {{"constraints", "explicit"}, {"screen", 2}};
  const PipelineResult result = run_pipeline(bundled_registry(), *problem, spec, RunSettings{});
  ASSERT_EQ(result.stages.size(), 2u);
  EXPECT_LT(result.stages[1].cost_out, 0.9 * result.stages[1].cost_in);
  EXPECT_NEAR(result.result.best_cost, 155.806, 0.01);
}

}  // namespace
}  // namespace columba::test
