// A fleet of one vehicle is uav_path: the same cost, gradient, constrained form and report, to
// the bit, on every bundled map.

#include <gtest/gtest.h>

#include <random>

#include "fleet_test_util.hpp"

namespace columba::fleet {
namespace {

class OneVehicleFleet : public ::testing::TestWithParam<std::string> {};

Vector random_in(const Bounds& b, std::mt19937_64& engine) {
  std::uniform_real_distribution<double> unit(0, 1);
  Vector x(b.dimension());
  for (Eigen::Index i = 0; i < x.size(); ++i)
    x[i] = b.lower[i] + (b.upper[i] - b.lower[i]) * unit(engine);
  return x;
}

TEST_P(OneVehicleFleet, IsUavPathToTheBit) {
  const auto fleet = test::fleet_of(test::one_vehicle_fleet(GetParam()), std::nullopt);
  const uav::UavPathProblem path(fleet->model()->vehicles.front());
  ASSERT_EQ(fleet->dimension(), path.dimension() + 1);
  ASSERT_EQ(fleet->constraint_count(), path.constraint_count());
  EXPECT_EQ(fleet->bounds().lower.head(path.dimension()), path.bounds().lower);
  EXPECT_EQ(fleet->bounds().upper.head(path.dimension()), path.bounds().upper);
  std::mt19937_64 engine(7);
  for (int trial = 0; trial < 6; ++trial) {
    const Vector x = random_in(fleet->bounds(), engine);
    const Vector p = x.head(path.dimension());
    EXPECT_EQ(fleet->evaluate(x), path.evaluate(p));
    Vector gf(fleet->dimension()), gp(path.dimension());
    EXPECT_EQ(fleet->evaluate_with_gradient(x, gf), path.evaluate_with_gradient(p, gp));
    EXPECT_EQ(gf.head(path.dimension()), gp);
    EXPECT_EQ(gf[path.dimension()], 0.0);
    Vector cf(fleet->constraint_count()), cp(path.constraint_count());
    const ConstrainedValue vf = fleet->evaluate_constrained(x, cf);
    const ConstrainedValue vp = path.evaluate_constrained(p, cp);
    EXPECT_EQ(vf.objective, vp.objective);
    EXPECT_EQ(vf.cost, vp.cost);
    EXPECT_EQ(cf, cp);
    const nlohmann::json rf = fleet->report(x), rp = path.report(p);
    EXPECT_EQ(rf["cost"], rp["cost"]);
    EXPECT_EQ(rf["vehicles"][0]["waypoints"], rp["waypoints"]);
    EXPECT_EQ(rf["vehicles"][0]["feasible"], rp["feasible"]);
    EXPECT_EQ(rf["feasible"], rp["feasible"]);
    EXPECT_TRUE(rf["min_separation"].is_null());
    EXPECT_EQ(rf["arrival_spread"], 0.0);
  }
  ASSERT_NE(fleet->path_form(), nullptr);
  const Vector x = random_in(fleet->bounds(), engine);
  const auto waypoints = fleet->path_form()->decision_to_waypoints(x);
  EXPECT_EQ(waypoints, path.path_form()->decision_to_waypoints(x.head(path.dimension())));
  EXPECT_EQ(fleet->path_form()->waypoints_to_decision(waypoints).size(), fleet->dimension());
}

INSTANTIATE_TEST_SUITE_P(Maps, OneVehicleFleet, ::testing::Values("map1", "map2", "map3"));

}  // namespace
}  // namespace columba::fleet
