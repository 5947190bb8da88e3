// Scenario files: every validation rule gives a usage error naming the file and the key.

#include <gtest/gtest.h>

#include <functional>
#include <map>

#include "columba/error.hpp"
#include "json_reader.hpp"
#include "test_support.hpp"
#include "uav_test_util.hpp"

namespace columba::uav {
namespace {

using nlohmann::json;

// Builds the model (so the terrain-dependent checks run too) and returns the usage error message.
std::string error_of(const json& scenario) {
  try {
    test::model_of(scenario);
  } catch (const Error& e) {
    EXPECT_TRUE(e.is_usage()) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "no error for " << scenario.dump();
  return {};
}

struct Case {
  const char* what;
  std::function<void(json&)> mutate;
  const char* expected;  // a fragment of the message after "scenario 'test.json': "
};

class ScenarioValidation : public ::testing::TestWithParam<Case> {};

TEST_P(ScenarioValidation, NamesFileAndKey) {
  json s = test::small_scenario();
  GetParam().mutate(s);
  const std::string message = error_of(s);
  EXPECT_NE(message.find("scenario 'test.json'"), std::string::npos) << message;
  EXPECT_NE(message.find(GetParam().expected), std::string::npos) << message;
}

const Case kCases[] = {
    {"missing", [](json& s) { s.erase("clearance"); }, "key 'clearance': missing"},
    {"missing_nested", [](json& s) { s["bounds"].erase("z_max"); }, "key 'bounds.z_max': missing"},
    {"missing_threat_key", [](json& s) { s["threats"][0].erase("level"); },
     "key 'threats[0].level': missing"},
    {"unknown", [](json& s) { s["colour"] = "red"; },
     "key 'colour': unknown key (valid keys: name"},
    {"unknown_nested", [](json& s) { s["terrain"]["gamma"] = 1; },
     "key 'terrain.gamma': unknown key"},
    {"type_integer", [](json& s) { s["waypoints"] = "30"; }, "key 'waypoints': must be an integer"},
    {"type_fraction", [](json& s) { s["waypoints"] = 2.5; }, "key 'waypoints': must be an integer"},
    {"type_number", [](json& s) { s["clearance"] = true; }, "key 'clearance': must be a number"},
    {"type_string", [](json& s) { s["name"] = 3; }, "key 'name': must be a string"},
    {"type_object", [](json& s) { s["weights"] = json::array(); },
     "key 'weights': must be an object"},
    {"type_array", [](json& s) { s["threats"] = json::object(); },
     "key 'threats': must be an array"},
    {"point_size",
     [](json& s) {
       s["start"] = {1, 2};
     },
     "key 'start': must be an array of 3 numbers"},
    {"point_type", [](json& s) { s["goal"][1] = "y"; }, "key 'goal[1]': must be a number"},
    {"radius_zero", [](json& s) { s["threats"][0]["radius"] = 0; },
     "key 'threats[0].radius': must be > 0 (got 0)"},
    {"level_negative", [](json& s) { s["threats"][0]["level"] = -1; },
     "key 'threats[0].level': must be >= 0 (got -1)"},
    {"weight_negative", [](json& s) { s["weights"]["threat"] = -0.1; },
     "key 'weights.threat': must be >= 0"},
    {"weight_sum", [](json& s) { s["weights"]["length"] = 0.7; },
     "key 'weights': length + threat + altitude must be 1 (got 1.2)"},
    {"waypoints_zero", [](json& s) { s["waypoints"] = 0; }, "key 'waypoints': must be in [1, "},
    {"z_order", [](json& s) { s["bounds"]["z_min"] = 10; }, "key 'bounds': z_min must be < z_max"},
    {"half_width", [](json& s) { s["bounds"]["half_width"] = 0; },
     "key 'bounds.half_width': must be > 0"},
    {"clearance_negative", [](json& s) { s["clearance"] = -1; }, "key 'clearance': must be >= 0"},
    {"same_xy",
     [](json& s) {
       s["goal"] = {0, 0, 5};
     },
     "key 'goal': must differ from start"},
    {"start_in_threat",
     [](json& s) {
       s["threats"][0]["x"] = 0.5;
       s["threats"][0]["y"] = 0.5;
     },
     "key 'start': the point lies inside threats[0]"},
    {"goal_in_threat",
     [](json& s) {
       s["threats"][0] = {{"x", 10}, {"y", 1}, {"radius", 2}, {"level", 1}};
     },
     "key 'goal': the point lies inside threats[0]"},
    {"start_below_terrain", [](json& s) { s["start"][2] = 0.4; },
     "key 'start': z = 0.4 is below the terrain plus clearance"},
    {"goal_below_terrain",
     [](json& s) {
       s["terrain"]["amplitude"] = 1;
       s["start"][2] = 5;
       s["goal"][2] = 0.1;
     },
     "key 'goal': z = 0.1 is below the terrain plus clearance"},
    {"root", [](json& s) { s = json::array(); }, "key '(root)': must be an object"},
};

INSTANTIATE_TEST_SUITE_P(Each, ScenarioValidation, ::testing::ValuesIn(kCases),
                         [](const auto& info) { return std::string(info.param.what); });

TEST(Scenario, SyntaxErrorGivesLineAndColumn) {
  const std::string text = "{\n  \"name\": \"x\",\n  \"start\": [1, 2,, 3]\n}\n";
  try {
    parse_scenario(text, "broken.json");
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_TRUE(e.is_usage());
    EXPECT_NE(message.find("scenario 'broken.json': line 3, column 18: JSON syntax error"),
              std::string::npos)
        << message;
  }
}

TEST(Scenario, NonFiniteNumberGivesItsPosition) {
  const std::string text = "{\"name\": \"x\",\n \"clearance\": -1e999}";
  try {
    parse_scenario(text, "huge.json");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_TRUE(e.is_usage());
    EXPECT_NE(std::string(e.what()).find("scenario 'huge.json': line 2, column 15: "
                                         "number out of range: -1e999"),
              std::string::npos)
        << e.what();
  }
}

TEST(Scenario, UnreadableFileIsNamed) {
  try {
    load_scenario_file("/nonexistent/scenario.json");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_TRUE(e.is_usage());
    EXPECT_NE(std::string(e.what()).find("'/nonexistent/scenario.json': cannot open"),
              std::string::npos);
  }
}

TEST(Scenario, ReadsEveryKey) {
  json s = test::small_scenario();
  s["description"] = "a test";
  s["best_known_cost"] = 12.5;
  const Scenario parsed = parse_scenario(s.dump(), "test.json");
  EXPECT_EQ(parsed.name, "small");
  EXPECT_EQ(parsed.description, "a test");
  EXPECT_EQ(parsed.goal.x, 10);
  EXPECT_EQ(parsed.threats.size(), 1u);
  EXPECT_EQ(parsed.threats[0].level, 2);
  EXPECT_EQ(parsed.weight_altitude, 0.2);
  EXPECT_EQ(parsed.half_width, 5);
  EXPECT_EQ(parsed.penalty, 100);
  EXPECT_EQ(parsed.best_known_cost, 12.5);
}

TEST(Scenario, PenaltyDefaultsToSpecValue) {
  json s = test::small_scenario();
  s.erase("penalty");
  EXPECT_EQ(parse_scenario(s.dump(), "test.json").penalty, 1e4);
}

TEST(Scenario, BundledMapsLoadWithTheirBestKnownCosts) {
  const std::map<std::string, std::pair<double, int>> expected = {
      {"map1", {125.19533643, 3}}, {"map2", {126.02499133, 5}}, {"map3", {132.31645055, 8}}};
  ASSERT_EQ(bundled_map_names(), (std::vector<std::string>{"map1", "map2", "map3"}));
  for (const auto& [name, cost_and_threats] : expected) {
    const Model m = test::bundled_model(name);
    EXPECT_EQ(m.scenario.name, name);
    EXPECT_EQ(m.scenario.best_known_cost, cost_and_threats.first);
    EXPECT_EQ(m.threat_count(), cost_and_threats.second);
    EXPECT_EQ(m.waypoints, 30);
    EXPECT_EQ(std::get<AnalyticTerrainSpec>(m.scenario.terrain).amplitude, 2);
  }
}

TEST(Scenario, BundledMapsMatchTheirSourceFiles) {
  for (const std::string& name : bundled_map_names()) {
    const auto file = columba::test::source_dir() / "problems/uav_path/maps" / (name + ".json");
    EXPECT_EQ(std::string(bundled_map(name)), columba::test::read_file(file)) << name;
  }
}

TEST(Scenario, UnknownBundledMapListsTheKnownOnes) {
  try {
    bundled_map("map9");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("unknown map 'map9' (bundled maps: map1, map2, map3)"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace columba::uav
