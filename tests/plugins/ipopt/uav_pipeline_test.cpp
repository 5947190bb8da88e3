// `lattice -> ipopt` on map1: the polish starts from the lattice's path, keeps it feasible, never
// makes it worse, and lands within 0.5 % of the map's best known cost.

#include <gtest/gtest.h>

#include "columba/pipeline.hpp"
#include "test_support.hpp"

namespace columba::test {
namespace {

TEST(IpoptPipeline, LatticeThenIpoptIsFeasibleOnMap1) {
  const auto problem = bundled_registry().make_problem("uav_path", {{"map", "map1"}});
  RunSettings settings;
  settings.seed = 1;
  const PipelineResult out =
      run_pipeline(bundled_registry(), *problem, parse_pipeline("lattice -> ipopt"), settings);
  ASSERT_EQ(out.stages.size(), 2u);
  const nlohmann::json report = problem->report(out.result.best_x);
  EXPECT_TRUE(report.at("feasible").get<bool>()) << report.dump();
  EXPECT_LE(out.stages[1].cost_out, out.stages[1].cost_in);
  EXPECT_LT(out.stages[1].cost_out, out.stages[0].cost_out) << "the polish improves the path";
  ASSERT_TRUE(problem->best_known_cost());
  EXPECT_LE(out.result.best_cost, 1.005 * *problem->best_known_cost());
}

}  // namespace
}  // namespace columba::test
