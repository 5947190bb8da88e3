// The NLopt refiners on the UAV problem (map1) from a fixed straight-line start.

#include <gtest/gtest.h>

#include <string>

#include "refiner_problems.hpp"
#include "test_support.hpp"

namespace columba::test {
namespace {

struct UavCase {
  std::string solver;
  nlohmann::json options;
  double max_ratio;  // cost out / cost in must stay below this
};

void PrintTo(const UavCase& c, std::ostream* out) { *out << c.solver << " " << c.options.dump(); }

class NloptOnUav : public ::testing::TestWithParam<UavCase> {};

TEST_P(NloptOnUav, LowersTheCostOfAStraightPathInsideTheBoundsAndTheBudget) {
  const UavCase& c = GetParam();
  const auto uav = bundled_registry().make_problem("uav_path", {{"map", "map1"}});
  const Vector start = straight_uav_start(*uav);
  const double cost_in = uav->evaluate(start);
  const Result result = refine(c.solver, c.options, *uav, start, evaluation_budget(5000));
  EXPECT_LT(result.best_cost, c.max_ratio * cost_in) << cost_in << " -> " << result.best_cost;
  EXPECT_TRUE(uav->bounds().contains(result.best_x));
  EXPECT_DOUBLE_EQ(result.best_cost, uav->evaluate(result.best_x));
  EXPECT_LE(result.evaluations, 5000);
}

INSTANTIATE_TEST_SUITE_P(
    NloptPlugin, NloptOnUav,
    ::testing::Values(UavCase{"nlopt:LD_MMA", nlohmann::json::object(), 0.5},
                      UavCase{"nlopt:LD_LBFGS", nlohmann::json::object(), 0.5},
                      UavCase{"nlopt:LD_CCSAQ", nlohmann::json::object(), 0.5},
                      UavCase{"nlopt:LN_SBPLX", {{"initial_step", 0.02}}, 0.5},
                      UavCase{"nlopt:LN_BOBYQA", {{"maxeval", 400}}, 0.9}));

}  // namespace
}  // namespace columba::test
