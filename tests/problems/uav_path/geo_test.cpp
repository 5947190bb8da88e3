// The scenario key "geo" (problems/uav_path/README.md): strict validation, and the report's
// "geo" and "ground" keys that mission export reads.

#include "geo.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "columba/error.hpp"
#include "test_support.hpp"
#include "uav_problem.hpp"
#include "uav_test_util.hpp"

namespace columba::uav {
namespace {

using ::testing::HasSubstr;

std::string error_of(const nlohmann::json& scenario) {
  try {
    parse_scenario(scenario.dump(), "geo.json");
  } catch (const Error& e) {
    EXPECT_TRUE(e.is_usage());
    return e.what();
  }
  return "";
}

nlohmann::json with_geo(const nlohmann::json& geo) {
  nlohmann::json s = test::small_scenario();
  s["geo"] = geo;
  return s;
}

TEST(ScenarioGeo, AnOriginIsReadAsLatitudeLongitudeAltitude) {
  const Scenario s = parse_scenario(with_geo({{"origin", {46.95, 7.45, 450}}}).dump(), "geo.json");
  ASSERT_TRUE(s.geo.has_value());
  EXPECT_FALSE(s.geo->raster_crs);
  EXPECT_EQ(s.geo->latitude_deg, 46.95);
  EXPECT_EQ(s.geo->longitude_deg, 7.45);
  EXPECT_EQ(s.geo->altitude_m, 450);
  EXPECT_FALSE(parse_scenario(test::small_scenario().dump(), "plain.json").geo.has_value());
}

TEST(ScenarioGeo, EveryBadGeoNamesItsKey) {
  EXPECT_THAT(error_of(with_geo({{"origin", {91, 7, 0}}})),
              HasSubstr("key 'geo.origin[0]': latitude_deg must be in [-90, 90] (got 91)"));
  EXPECT_THAT(error_of(with_geo({{"origin", {45, -180.5, 0}}})),
              HasSubstr("key 'geo.origin[1]': longitude_deg must be in [-180, 180] (got -180.5)"));
  EXPECT_THAT(error_of(with_geo({{"origin", {45, 7, "high"}}})),
              HasSubstr("key 'geo.origin[2]': altitude_m must be a number"));
  EXPECT_THAT(error_of(with_geo({{"origin", {45, 7, 1e308}}})),
              HasSubstr("key 'geo.origin[2]': altitude_m must be in [-11000, 50000] (got 1e+308)"));
  EXPECT_THAT(error_of(with_geo({{"origin", {45, 7, -12000}}})),
              HasSubstr("key 'geo.origin[2]': altitude_m must be in [-11000, 50000] (got -12000)"));
  EXPECT_THAT(
      error_of(with_geo({{"origin", {45, 7}}})),
      HasSubstr("key 'geo.origin': must be [latitude_deg, longitude_deg, altitude_m] (got 2"));
  EXPECT_THAT(error_of(with_geo({{"origin", 45}})),
              HasSubstr("key 'geo.origin': must be an array"));
  EXPECT_THAT(error_of(with_geo({{"origin", {45, 7, 0}}, {"datum", "WGS84"}})),
              HasSubstr("key 'geo.datum': unknown key (valid keys: origin, crs, altitude_m)"));
  EXPECT_THAT(error_of(with_geo(nlohmann::json::object())),
              HasSubstr("key 'geo': give exactly one"));
  EXPECT_THAT(error_of(with_geo({{"origin", {45, 7, 0}}, {"altitude_m", 3}})),
              HasSubstr("key 'geo.altitude_m': with geo.origin the altitude is origin[2]"));
  EXPECT_THAT(error_of(with_geo({{"crs", "raster"}})),
              HasSubstr("key 'geo.crs': \"raster\" needs a raster terrain (terrain.raster)"));
  EXPECT_THAT(error_of(with_geo({{"crs", "EPSG:4326"}})),
              HasSubstr("key 'geo.crs': the only CRS a scenario may name is \"raster\""));
  EXPECT_THAT(error_of(with_geo("here")), HasSubstr("key 'geo': must be an object"));
}

TEST(ScenarioGeo, NonFiniteOriginIsRefused) {
  // JSON has no infinity; the largest double times ten overflows in the parser, which the
  // reader reports as a non-finite number.
  std::string text = with_geo({{"origin", {45, 7, 1}}}).dump();
  text.replace(text.find("[45,7,1]"), 8, "[45,7,1e999]");
  try {
    parse_scenario(text, "geo.json");
    FAIL() << "accepted 1e999";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("number out of range: 1e999"));
  }
}

TEST(ScenarioGeo, TheReportCarriesTheFrameAndTheGroundUnderEachVertex) {
  nlohmann::json s = test::small_scenario();
  s["terrain"]["amplitude"] = 1.5;
  s["start"] = {0, 0, 4};
  s["goal"] = {10, 0, 4};
  s["geo"] = {{"origin", {-33.5, 151.25, 12.5}}};
  const UavPathProblem problem(test::model_of(s), true);
  const Model& m = problem.model();
  const Vector x = test::straight_line(m, 4);
  const nlohmann::json report = problem.report(x);
  EXPECT_EQ(report["geo"]["crs"],
            "+proj=aeqd +lat_0=-33.5 +lon_0=151.25 +datum=WGS84 +units=km +no_defs +type=crs");
  EXPECT_EQ(report["geo"]["local_to_crs"], nlohmann::json({0.0, 1.0, 0.0, 0.0, 0.0, 1.0}));
  EXPECT_EQ(report["geo"]["altitude_m"], 12.5);
  ASSERT_EQ(report["ground"].size(), 3u);
  EXPECT_EQ(report["ground"][0].get<double>(), m.terrain->height(0, 0));
  const auto& p = report["waypoints"][0];
  EXPECT_EQ(report["ground"][1].get<double>(),
            m.terrain->height(p[0].get<double>(), p[1].get<double>()));
  EXPECT_EQ(report["ground"][2].get<double>(), m.terrain->height(10, 0));
  EXPECT_GT(report["ground"][0].get<double>(), 0);  // the terrain is not flat: a real check
  EXPECT_FALSE(
      UavPathProblem(test::model_of(test::small_scenario()), true).report(x).contains("geo"));
}

TEST(ScenarioGeo, ARasterFrameMapsTheScenarioCellsToTheFilesGeotransform) {
  nlohmann::json s = nlohmann::json::parse(columba::test::read_file(
      columba::test::source_dir() / "examples/missions/christmas_geo.json"));
  const auto scenario = parse_scenario(s.dump(), "christmas_geo.json",
                                       columba::test::source_dir() / "examples/missions");
  const Model m = build_model(scenario, std::nullopt);
  const nlohmann::json geo = describe_geo(m);
  EXPECT_THAT(geo["crs"].get<std::string>(), HasSubstr("MGA zone 48"));
  // gdalinfo: origin (566710, 8842640), 5 m cells, row 0 north; the scenario: origin (0, 0),
  // 0.005 km cells with rows running +y. So X = 566710 + 1000·x, Y = 8842640 − 1000·y.
  EXPECT_EQ(geo["local_to_crs"],
            nlohmann::json({566710.000000000931323, 1000.0, 0.0, 8842640.0, 0.0, -1000.0}));
  EXPECT_EQ(geo["altitude_m"], 0.0);
}

}  // namespace
}  // namespace columba::uav
