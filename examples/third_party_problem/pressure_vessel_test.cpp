// The plugin's own test (docs/plugins.md, "Testing a plugin"): loads columba_pressure_vessel.so
// from the build folder as the CLI does, and checks its options, its bounds and a feasible design.

#include <gtest/gtest.h>

#include <columba/registry.hpp>

namespace {

const columba::Registry& registry() {
  static const columba::Registry registry({PRESSURE_VESSEL_PLUGIN_DIR});
  return registry;
}

TEST(PressureVessel, LoadsFromTheBuildFolder) {
  EXPECT_TRUE(registry().failures().empty()) << registry().failures().front().reason;
  const auto problem = registry().make_problem("pressure_vessel", {{"thickness", "discrete"}});
  EXPECT_EQ(problem->dimension(), 4);
  ASSERT_TRUE(problem->best_known_cost().has_value());
}

TEST(PressureVessel, ALargeVesselIsFeasibleAndCostsItsMaterial) {
  const auto problem = registry().make_problem("pressure_vessel", {});
  const columba::Vector x{{2.0, 2.0, 100.0, 100.0}};  // thick plates, far more than 750 ft^3
  const auto report = problem->report(x);
  EXPECT_TRUE(report["feasible"].get<bool>());
  EXPECT_DOUBLE_EQ(problem->evaluate(x), report["material_cost"].get<double>());
}

}  // namespace
