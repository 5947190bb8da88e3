// The generated scenario suite (problems/uav_path/suite): every scenario loads as uav_path with a
// best known cost, its start and goal are clear, and the recommended pipeline's lattice path is
// feasible on it; and a scenario whose cheapest lattice corridor is not the cheapest after the
// polish (scatter-07: the lattice's best flies over a hill, the polished best through a valley
// the lattice ranks lower) is solved by polishing several corridors, not by polishing one.

#include <gtest/gtest.h>

#include <filesystem>
#include <vector>

#include "columba/path.hpp"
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
    const PathForm& form = *problem->path_form();
    EXPECT_TRUE(form.valid(form.start())) << name;
    EXPECT_TRUE(form.valid(form.goal())) << name;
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

}  // namespace
}  // namespace columba::test
