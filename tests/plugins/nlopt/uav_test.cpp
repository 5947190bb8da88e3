// The NLopt refiners on the UAV problem (map1) from a fixed straight-line start.

#include <gtest/gtest.h>

#include <string>

#include "refiner_on_uav.hpp"
#include "test_support.hpp"

namespace columba::test {
namespace {

INSTANTIATE_TEST_SUITE_P(NloptPlugin, RefinerOnUav,
                         ::testing::Values(UavCase{"nlopt:LD_MMA", nlohmann::json::object(), 0.5},
                                           UavCase{"nlopt:LD_LBFGS", nlohmann::json::object(), 0.5},
                                           UavCase{"nlopt:LD_CCSAQ", nlohmann::json::object(), 0.5},
                                           UavCase{"nlopt:LN_SBPLX", {{"initial_step", 0.02}}, 0.5},
                                           UavCase{"nlopt:LN_BOBYQA", {{"maxeval", 400}}, 0.9}));

}  // namespace
}  // namespace columba::test
