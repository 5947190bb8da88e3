// The fleet scenario reader: a valid file's values, and every mistake a usage error naming the
// file and the key.

#include <gtest/gtest.h>

#include "columba/error.hpp"
#include "fleet_model.hpp"
#include "fleet_test_util.hpp"

namespace columba::fleet {
namespace {

std::string error_of(const nlohmann::json& scenario) {
  try {
    build_fleet_model(parse_fleet_scenario(scenario.dump(), "fleet.json"), std::nullopt,
                      std::nullopt);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(FleetScenario, ReadsVehiclesSpeedsSeparationAndArrival) {
  nlohmann::json s = test::crossing_fleet();
  s["vehicles"][1]["speed"] = {{"min", 0.02}, {"max", 0.05}};
  const FleetScenario parsed = parse_fleet_scenario(s.dump(), "fleet.json");
  ASSERT_EQ(parsed.vehicles.size(), 2u);
  EXPECT_EQ(parsed.vehicles[0].name, "a");
  EXPECT_EQ(parsed.vehicles[0].speed.max, 0.1);
  EXPECT_EQ(parsed.vehicles[1].speed.min, 0.02);
  EXPECT_EQ(parsed.vehicles[1].goal.x, 40);
  EXPECT_EQ(parsed.separation, 2);
  EXPECT_EQ(parsed.arrival, ArrivalMode::simultaneous);
  EXPECT_EQ(parsed.tolerance, 5);
  const FleetModel m = build_fleet_model(parsed, std::nullopt, std::nullopt);
  EXPECT_EQ(m.dimension, 2 * (3 * 4 + 1));
  EXPECT_EQ(m.offsets[1], 13);
  EXPECT_EQ(m.time_samples, 57);  // ceil(2·√(40² + 40²)/2)
}

TEST(FleetScenario, MistakesNameTheKey) {
  const auto with = [](const char* pointer, const nlohmann::json& value) {
    nlohmann::json s = test::crossing_fleet();
    s[nlohmann::json::json_pointer(pointer)] = value;
    return error_of(s);
  };
  EXPECT_NE(
      with("/vehicles", nlohmann::json::array()).find("key 'vehicles': must hold at least one"),
      std::string::npos);
  EXPECT_NE(with("/vehicles/1/name", "a").find("key 'vehicles[1].name': 'a' names another"),
            std::string::npos);
  EXPECT_NE(with("/vehicles/0/name", "../up").find("key 'vehicles[0].name': must be letters"),
            std::string::npos);
  EXPECT_NE(with("/speed/max", 0.01).find("key 'speed': min must be < max"), std::string::npos);
  EXPECT_NE(with("/vehicles/0/speed", {{"min", -1}, {"max", 1}})
                .find("key 'vehicles[0].speed.min': must be > 0"),
            std::string::npos);
  EXPECT_NE(with("/arrival/mode", "late").find("key 'arrival.mode': must be \"simultaneous\" or"),
            std::string::npos);
  EXPECT_NE(with("/arrival", {{"mode", "free"}, {"tolerance", 3}})
                .find("key 'arrival.tolerance': unknown key"),
            std::string::npos);
  EXPECT_NE(with("/separation", -1).find("key 'separation': must be >= 0"), std::string::npos);
  EXPECT_NE(with("/vehicles/1/start", {1, 1, 1}).find("key 'vehicles[1].start': lies"),
            std::string::npos);
  EXPECT_NE(with("/vehicles/1/goal", {0, 40, 3}).find("key 'vehicles[1].goal': must differ"),
            std::string::npos);
  EXPECT_NE(with("/vehicles/0/start", {30, 8, 1})
                .find("key 'vehicles[0].start': the point lies "
                      "inside threats[0]"),
            std::string::npos);
  EXPECT_NE(with("/vehicles/0/waypoints", 0).find("key 'vehicles[0].waypoints': must be in"),
            std::string::npos);
  EXPECT_NE(with("/start", {0, 0, 1}).find("key 'start': unknown key"), std::string::npos);
  nlohmann::json no_speed = test::crossing_fleet();
  no_speed.erase("speed");
  EXPECT_NE(error_of(no_speed).find("key 'vehicles[0].speed': missing"), std::string::npos);
  EXPECT_EQ(error_of(test::crossing_fleet()), "");
}

}  // namespace
}  // namespace columba::fleet
