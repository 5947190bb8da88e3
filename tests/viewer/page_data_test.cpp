// The page data of `columba view` for fleets (view/page_data.hpp): per problem the vehicles of
// its least-cost run that reports "vehicles" (docs/plugins.md, "Several paths"), each with its
// path (start, waypoints, goal, or "path"), speed, arrival time and colour, and the report's
// required and least separation; null for a problem whose runs report no fleet.

#include "view/page_data.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace columba::test {
namespace {

using Json = nlohmann::json;

Json vehicle(const std::string& name, double speed, double offset) {
  return {{"name", name},
          {"speed", speed},
          {"arrival_time", 100 * offset},
          {"feasible", offset < 2},
          {"start", {0, offset, 1}},
          {"waypoints", {{5, offset, 2}, {10, offset, 2.5}}},
          {"goal", {20, offset, 1}}};
}

// A record as `columba bench` writes it, its report a fleet of the given vehicles.
Json fleet_record(const std::string& problem, const std::string& pipeline, int run, double cost,
                  Json vehicles) {
  return {{"problem", "uav_fleet"},
          {"problem_label", problem},
          {"pipeline_label", pipeline},
          {"run", run},
          {"best_cost", cost},
          {"seconds", 0.5},
          {"evaluations", 100},
          {"trace", Json::array()},
          {"report",
           {{"vehicles", std::move(vehicles)},
            {"feasible", true},
            {"separation", 1.5},
            {"min_separation", 2.25 + run}}}};
}

Json two_vehicles() { return Json::array({vehicle("alpha", 0.05, 1), vehicle("bravo", 0.04, 3)}); }

TEST(ViewerPageData, FleetIsTheLeastCostRunsVehicles) {
  const std::vector<Json> records = {fleet_record("cross", "A", 0, 9, two_vehicles()),
                                     fleet_record("cross", "B", 0, 4, two_vehicles()),
                                     fleet_record("cross", "A", 1, 7, two_vehicles())};
  const Json data = cli::view_page_data(records, "fleet");
  ASSERT_EQ(data["problems"].size(), 1u);
  const Json& fleet = data["problems"][0]["fleet"];
  ASSERT_TRUE(fleet.is_object()) << data.dump();
  EXPECT_EQ(fleet["run"], 1);  // records[1], cost 4
  const Json& run = data["problems"][0]["runs"][fleet["run"].get<std::size_t>()];
  EXPECT_EQ(run["cost"], 4);
  EXPECT_EQ(fleet["separation"], 1.5);
  EXPECT_EQ(fleet["min_separation"], 2.25);
  ASSERT_EQ(fleet["vehicles"].size(), 2u);
  const Json& alpha = fleet["vehicles"][0];
  EXPECT_EQ(alpha["name"], "alpha");
  EXPECT_EQ(alpha["speed"], 0.05);
  EXPECT_EQ(alpha["arrival_time"], 100);
  EXPECT_EQ(alpha["feasible"], true);
  EXPECT_EQ(alpha["path"], Json::parse("[[0, 1, 1], [5, 1, 2], [10, 1, 2.5], [20, 1, 1]]"));
  EXPECT_EQ(fleet["vehicles"][1]["feasible"], false);
  EXPECT_NE(alpha["colour"], fleet["vehicles"][1]["colour"]);
}

// A fleet has no path at the top level of its report: no pipeline path is drawn for it.
TEST(ViewerPageData, FleetRunsHaveNoPipelinePath) {
  const Json data =
      cli::view_page_data({fleet_record("cross", "A", 0, 3, two_vehicles())}, "fleet");
  const Json& problem = data["problems"][0];
  EXPECT_TRUE(problem["best"].empty());
  EXPECT_TRUE(problem["runs"][0]["path"].empty());
}

TEST(ViewerPageData, EachProblemHasItsOwnFleetOrNone) {
  Json three = two_vehicles();
  three.push_back(vehicle("charlie", 0.06, 2));
  Json lone_path = fleet_record("lone", "A", 0, 1, Json::array());
  lone_path["problem"] = "uav_path";
  lone_path["report"] = {{"path", {{0, 0, 1}, {1, 1, 1}}}, {"feasible", true}};
  const Json data = cli::view_page_data({fleet_record("cross2", "A", 0, 5, two_vehicles()),
                                         fleet_record("cross3", "A", 0, 6, three), lone_path},
                                        "campaign");
  ASSERT_EQ(data["problems"].size(), 3u);
  EXPECT_EQ(data["problems"][0]["fleet"]["vehicles"].size(), 2u);
  EXPECT_EQ(data["problems"][1]["fleet"]["vehicles"].size(), 3u);
  EXPECT_EQ(data["problems"][1]["fleet"]["vehicles"][2]["name"], "charlie");
  EXPECT_TRUE(data["problems"][2]["fleet"].is_null());
  EXPECT_EQ(data["problems"][2]["best"].size(), 1u);
}

// The keys the page needs beyond a path are optional: a vehicle without a name is numbered, a
// report without "separation" gives null, and a vehicle's own "path" is taken as it is.
TEST(ViewerPageData, MissingFleetKeysAreNullOrNumbered) {
  Json vehicles =
      Json::array({{{"path", {{0, 0, 1}, {3, 4, 1}}}, {"speed", 0.1}}, vehicle("bravo", 0.04, 3)});
  Json record = fleet_record("cross", "A", 0, 5, vehicles);
  record["report"].erase("separation");
  record["report"]["min_separation"] = nullptr;
  const Json fleet = cli::view_page_data({record}, "fleet")["problems"][0]["fleet"];
  EXPECT_TRUE(fleet["separation"].is_null());
  EXPECT_TRUE(fleet["min_separation"].is_null());
  EXPECT_EQ(fleet["vehicles"][0]["name"], "vehicle 0");
  EXPECT_EQ(fleet["vehicles"][0]["path"], Json::parse("[[0, 0, 1], [3, 4, 1]]"));
  EXPECT_TRUE(fleet["vehicles"][0]["arrival_time"].is_null());
}

// Numbers are kept to six significant digits, as every number of the page.
TEST(ViewerPageData, FleetNumbersAreShortened) {
  Json vehicles = Json::array({vehicle("alpha", 0.0123456789, 1)});
  vehicles[0]["goal"] = {20.123456789, 1, 1};
  const Json fleet = cli::view_page_data({fleet_record("cross", "A", 0, 5, vehicles)},
                                         "fleet")["problems"][0]["fleet"];
  EXPECT_EQ(fleet["vehicles"][0]["speed"], 0.0123457);
  EXPECT_EQ(fleet["vehicles"][0]["path"][3][0], 20.1235);
}

}  // namespace
}  // namespace columba::test
