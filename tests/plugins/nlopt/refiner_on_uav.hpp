#pragma once
// One parameterised test shared by the NLopt and Ceres suites: a refiner on the UAV problem (map1)
// from a fixed straight-line start lowers the cost inside the bounds and the budget. Each suite
// instantiates it with its own solvers.

#include <gtest/gtest.h>

#include <ostream>
#include <string>

#include "refiner_problems.hpp"
#include "test_support.hpp"

namespace columba::test {

struct UavCase {
  std::string solver;
  nlohmann::json options;
  double max_ratio;  // cost out / cost in must stay below this
};

void PrintTo(const UavCase& c, std::ostream* out) { *out << c.solver << " " << c.options.dump(); }

class RefinerOnUav : public ::testing::TestWithParam<UavCase> {};

TEST_P(RefinerOnUav, LowersTheCostOfAStraightPathInsideTheBoundsAndTheBudget) {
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

}  // namespace columba::test
