// `lattice -> ipopt` on map1: the polish starts from the lattice's path, keeps it feasible, never
// makes it worse, and lands within 0.5 % of the map's best known cost; with the Hessian from
// differences over uav_path's band it takes Newton's few iterations to L-BFGS's cost.

#include <gtest/gtest.h>

#include <string>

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

TEST(IpoptPipeline, NewtonStepsOnTheBandReachTheLbfgsCostInFewIterations) {
  const auto problem = bundled_registry().make_problem("uav_path", {{"map", "map1"}});
  RunSettings settings;
  settings.seed = 1;
  const auto polish = [&](const std::string& hessian) {
    PipelineSpec spec = parse_pipeline("lattice -> ipopt");
    spec.stages[1].options = {{"hessian_approximation", hessian}};
    return run_pipeline(bundled_registry(), *problem, spec, settings).stages.at(1);
  };
  const auto newton = polish("auto"), lbfgs = polish("limited-memory");
  EXPECT_LE(newton.iterations, 40);
  EXPECT_GT(lbfgs.iterations, 2 * newton.iterations);
  EXPECT_NEAR(newton.cost_out, lbfgs.cost_out, 1e-6 * lbfgs.cost_out);
}

}  // namespace
}  // namespace columba::test
