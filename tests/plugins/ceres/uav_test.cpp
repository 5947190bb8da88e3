// The Ceres refiners on the UAV problem (map1) from a fixed straight-line start.

#include <gtest/gtest.h>

#include <string>

#include "refiner_on_uav.hpp"
#include "test_support.hpp"

namespace columba::test {
namespace {

INSTANTIATE_TEST_SUITE_P(CeresPlugin, RefinerOnUav,
                         ::testing::Values(UavCase{"ceres:lm", {{"max_iterations", 20}}, 0.5},
                                           UavCase{"ceres:dogleg", {{"max_iterations", 20}}, 0.5},
                                           UavCase{"ceres:lbfgs", nlohmann::json::object(), 0.5},
                                           UavCase{"ceres:bfgs", nlohmann::json::object(), 0.5},
                                           UavCase{"ceres:ncg", nlohmann::json::object(), 0.5}));

}  // namespace
}  // namespace columba::test
