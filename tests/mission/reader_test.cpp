// The strict reader of every mission format: the small valid file of each format (the fuzz
// targets' seeds, tests/fuzz/corpus/mission_*/minimal.*) read as written, then spoiled one value
// at a time. Each spoiled file is refused with a usage error naming the file, the item and the
// key: no value read as a default (a null latitude, lat="abc"), no number that is not one
// ("nan", "16.5" for a command), no JSON value of the wrong type, no vertex off the Earth or so
// high that what is computed from it overflows.

#include <gmock/gmock.h>

#include "columba/error.hpp"
#include "columba/mission/formats.hpp"
#include "mission_test_support.hpp"

namespace columba::mission {
namespace {

using ::testing::HasSubstr;

std::string seed(const std::string& folder, const std::string& name) {
  return columba::test::read_file(columba::test::source_dir() / "tests/fuzz/corpus" / folder /
                                  name);
}

struct Seed {
  Format format;
  std::string text;
};

Seed seed_of(Format format) {
  switch (format) {
    case Format::kPlan:
      return {format, seed("mission_plan", "minimal.plan")};
    case Format::kWpl:
      return {format, seed("mission_wpl", "minimal.waypoints")};
    case Format::kKml:
      return {format, seed("mission_kml", "minimal.kml")};
    case Format::kGeoJson:
      return {format, seed("mission_geojson", "minimal.geojson")};
    case Format::kGpx:
      return {format, seed("mission_gpx", "minimal.gpx")};
  }
  return {format, ""};
}

TEST(MissionReader, EachFormatsSeedReadsAsWritten) {
  for (const auto& f : kFormats) {
    SCOPED_TRACE(f.name);
    const Seed s = seed_of(f.value);
    const ImportedPath path = read_mission_text("m", s.text, f.value);
    ASSERT_EQ(path.vertices.size(), 2u);
    EXPECT_EQ(path.vertices[0].latitude_deg, 47);
    EXPECT_EQ(path.vertices[0].longitude_deg, 7);
    EXPECT_EQ(path.vertices[1].latitude_deg, 47.01);
    EXPECT_EQ(path.vertices[1].longitude_deg, 7.01);
  }
  const ImportedPath plan = read_mission_text("m", seed_of(Format::kPlan).text, Format::kPlan);
  EXPECT_EQ(plan.home_amsl_m, 450);
  EXPECT_EQ(plan.vertices[1].height_m, 120);
  EXPECT_EQ(plan.vertices[1].reference, AltitudeReference::kHome);
  EXPECT_EQ(plan.vertices[1].item, "mission.items[2]");
}

struct Spoiled {
  std::string name;
  Format format;
  std::string from, to;
  std::string fragment;
};

std::string spoil(const Spoiled& c) {
  std::string text = seed_of(c.format).text;
  const auto at = text.find(c.from);
  EXPECT_NE(at, std::string::npos) << c.name << ": no '" << c.from << "' in the seed";
  return at == std::string::npos ? text : text.replace(at, c.from.size(), c.to);
}

class SpoiledSeed : public ::testing::TestWithParam<Spoiled> {};

TEST_P(SpoiledSeed, IsRefusedNamingTheFileTheItemAndTheKey) {
  const Spoiled& c = GetParam();
  try {
    read_mission_text("dir/m.file", spoil(c), c.format);
    ADD_FAILURE() << c.name << " was read";
  } catch (const Error& e) {
    EXPECT_TRUE(e.is_usage()) << e.what();
    EXPECT_THAT(e.what(), HasSubstr("mission 'dir/m.file': "));
    EXPECT_THAT(e.what(), HasSubstr(c.fragment));
    EXPECT_THAT(e.what(), ::testing::Not(HasSubstr("json.exception")));
  }
}

const std::string kWpItem =
    R"("command": 16, "frame": 3, "params": [0, 0, 0, null, 47.01, 7.01, 120.0])";

// clang-format off
const Spoiled kSpoiled[] = {
    {"PlanEmpty", Format::kPlan, std::string(seed_of(Format::kPlan).text), "", "line 1, column 1: JSON syntax error"},
    {"PlanNan", Format::kPlan, "120.0]", "NaN]", "line 15, column"},
    {"PlanDuplicateKey", Format::kPlan, R"("version": 1,)", R"("version": 1, "version": 2,)", "duplicate key \"version\""},
    {"PlanArray", Format::kPlan, std::string(seed_of(Format::kPlan).text), "[1, 2]", "key '(root)': must be an object (got array)"},
    {"PlanFileTypeNumber", Format::kPlan, R"("fileType": "Plan")", R"("fileType": 1)", "key 'fileType': must be a string (got number)"},
    {"PlanFileTypeFence", Format::kPlan, R"("fileType": "Plan")", R"("fileType": "Fence")", "key 'fileType': must be \"Plan\""},
    {"PlanNoMission", Format::kPlan, R"("mission": {)", R"("missions": {)", "key 'mission': missing"},
    {"PlanItemsObject", Format::kPlan, R"("items": [)", R"("items": {}, "list": [)", "key 'mission.items': must be an array (got object)"},
    {"PlanHomeString", Format::kPlan, "[47.0, 7.0, 450.0]", R"(["47", 7.0, 450.0])", "key 'mission.plannedHomePosition[0]': must be a number (got string)"},
    {"PlanHomeShort", Format::kPlan, "[47.0, 7.0, 450.0]", "[47.0, 7.0]", "key 'mission.plannedHomePosition': must be [latitude, longitude, altitude AMSL] (got 2 values)"},
    {"PlanTypeNumber", Format::kPlan, R"({"type": "SimpleItem", "command": 16)", R"({"type": 5, "command": 16)", "key 'mission.items[2].type': must be a string (got number)"},
    {"PlanComplexItem", Format::kPlan, R"({"type": "SimpleItem", "command": 16)", R"({"type": "ComplexItem", "command": 16)", "key 'mission.items[2].type': only SimpleItems"},
    {"PlanCommandString", Format::kPlan, R"("command": 16,)", R"("command": "16",)", "key 'mission.items[2].command': must be an integer (got string)"},
    {"PlanCommandFraction", Format::kPlan, R"("command": 16,)", R"("command": 16.5,)", "key 'mission.items[2].command': must be an integer (got 16.5)"},
    {"PlanCommandMissing", Format::kPlan, R"("command": 16,)", "", "key 'mission.items[2].command': missing"},
    {"PlanFrameString", Format::kPlan, kWpItem, R"("command": 16, "frame": "0", "params": [0, 0, 0, null, 47.01, 7.01, 120.0])", "key 'mission.items[2].frame': must be an integer (got string)"},
    {"PlanFrameUnknown", Format::kPlan, kWpItem, R"("command": 16, "frame": 7, "params": [0, 0, 0, null, 47.01, 7.01, 120.0])", "key 'mission.items[2].frame': MAV_FRAME 7 is not a global frame"},
    {"PlanParamsShort", Format::kPlan, "null, 47.01, 7.01, 120.0]", "null, 47.01, 7.01]", "key 'mission.items[2].params': must be seven values"},
    {"PlanLatitudeNull", Format::kPlan, "47.01, 7.01, 120.0]", "null, 7.01, 120.0]", "key 'mission.items[2].params[4]': must be a number (got null)"},
    {"PlanLatitudeString", Format::kPlan, "47.01, 7.01, 120.0]", R"("47.01", 7.01, 120.0])", "key 'mission.items[2].params[4]': must be a number (got string)"},
    {"PlanLatitudeHuge", Format::kPlan, "47.01, 7.01, 120.0]", "1e308, 7.01, 120.0]", "mission.items[2]: latitude must be in [-90, 90] (got 1e+308)"},
    {"PlanLatitudeOutOfRange", Format::kPlan, "47.01, 7.01, 120.0]", "95, 7.01, 120.0]", "mission.items[2]: latitude must be in [-90, 90] (got 95)"},
    {"PlanLongitudeOutOfRange", Format::kPlan, "47.01, 7.01, 120.0]", "47.01, 181, 120.0]", "mission.items[2]: longitude must be in [-180, 180] (got 181)"},
    {"PlanAltitudeHuge", Format::kPlan, "47.01, 7.01, 120.0]", "47.01, 7.01, 1e308]", "mission.items[2]: altitude must be in [-1e+06, 1e+06] (got 1e+308)"},
    {"PlanAltitudeNull", Format::kPlan, "47.01, 7.01, 120.0]", "47.01, 7.01, null]", "key 'mission.items[2].params[6]': must be a number (got null)"},
    {"PlanNumberBeyondDouble", Format::kPlan, "47.01, 7.01, 120.0]", "47.01, 7.01, 1e400]", "number out of range: 1e400"},

    {"WplHeader", Format::kWpl, "QGC WPL 110", "QGC", "line 1: expected the header 'QGC WPL 110'"},
    {"WplFieldCount", Format::kWpl, "47.01\t7.01\t120\t1", "47.01\t7.01", "line 5: expected 12 fields"},
    {"WplLatitudeNan", Format::kWpl, "47.01\t7.01", "nan\t7.01", "line 5: LATITUDE must be a finite number (got 'nan')"},
    {"WplLatitudeInf", Format::kWpl, "47.01\t7.01", "inf\t7.01", "line 5: LATITUDE must be a finite number (got 'inf')"},
    {"WplLatitudeWord", Format::kWpl, "47.01\t7.01", "abc\t7.01", "line 5: LATITUDE must be a finite number (got 'abc')"},
    {"WplLatitudeOutOfRange", Format::kWpl, "47.01\t7.01", "95\t7.01", "line 5: latitude must be in [-90, 90] (got 95)"},
    {"WplAltitudeHuge", Format::kWpl, "7.01\t120", "7.01\t1e308", "line 5: altitude must be in [-1e+06, 1e+06] (got 1e+308)"},
    {"WplCommandFraction", Format::kWpl, "3\t0\t3\t16\t", "3\t0\t3\t16.5\t", "line 5: COMMAND must be an integer (got '16.5')"},
    {"WplFrameFraction", Format::kWpl, "3\t0\t3\t16\t", "3\t0\t0.5\t16\t", "line 5: FRAME must be an integer (got '0.5')"},
    {"WplIndexHuge", Format::kWpl, "3\t0\t3\t16\t", "1e300\t0\t3\t16\t", "line 5: INDEX must be an integer (got '1e300')"},
    {"WplParamWord", Format::kWpl, "3\t0\t3\t16\t0\t", "3\t0\t3\t16\tx\t", "line 5: PARAM1 must be a number (got 'x')"},
    {"WplFrameUnknown", Format::kWpl, "3\t0\t3\t16\t", "3\t0\t7\t16\t", "line 5: FRAME: MAV_FRAME 7 is not a global frame"},
    {"WplHomeNotAmsl", Format::kWpl, "0\t1\t0\t16", "0\t1\t3\t16", "line 2: the home item (INDEX 0) must be in FRAME 0"},

    {"KmlNotXml", Format::kKml, "<?xml", "<<?xml", "not XML"},
    {"KmlLongitudeWord", Format::kKml, "7.01,47.01,570", "abc,47.01,570", "LineString 0, point 1: longitude must be a finite number (got 'abc')"},
    {"KmlAltitudeNan", Format::kKml, "7.01,47.01,570", "7.01,47.01,nan", "LineString 0, point 1: altitude must be a finite number (got 'nan')"},
    {"KmlAltitudeMissing", Format::kKml, "7.01,47.01,570", "7.01,47.01", "LineString 0, point 1: the path's points are longitude,latitude,altitude"},
    {"KmlAltitudeEmpty", Format::kKml, "7.01,47.01,570", "7.01,47.01,", "LineString 0, point 1: altitude must be a finite number (got '')"},
    {"KmlFourValues", Format::kKml, "7.01,47.01,570", "7.01,47.01,570,1", "LineString 0, point 1: more than three values"},
    {"KmlAltitudeHuge", Format::kKml, "7.01,47.01,570", "7.01,47.01,1e308", "point 1 of the path: altitude must be in [-1e+06, 1e+06] (got 1e+308)"},
    {"KmlLatitudeOutOfRange", Format::kKml, "7.01,47.01,570", "7.01,95,570", "point 1 of the path: latitude must be in [-90, 90] (got 95)"},
    {"KmlPolygonWord", Format::kKml, "7.1,47 7.1,47.1", "7.1,x 7.1,47.1", "coordinates 0, point 1: latitude must be a finite number (got 'x')"},
    {"KmlClampedToGround", Format::kKml, "<altitudeMode>absolute</altitudeMode>", "", "altitudeMode is clampToGround"},

    {"GeoJsonSyntax", Format::kGeoJson, "\"FeatureCollection\",", "\"FeatureCollection\"", "line 3, column"},
    {"GeoJsonBeyondDouble", Format::kGeoJson, "[7.01, 47.01, 620.0]", "[7.01, 47.01, 1e999]", "number out of range: 1e999"},
    {"GeoJsonLongitudeString", Format::kGeoJson, "[7.01, 47.01, 620.0]", R"(["7.01", 47.01, 620.0])", "key 'features[0].geometry.coordinates[1][0]': must be a number (got string)"},
    {"GeoJsonHeightNull", Format::kGeoJson, "[7.01, 47.01, 620.0]", "[7.01, 47.01, null]", "key 'features[0].geometry.coordinates[1][2]': must be a number (got null)"},
    {"GeoJsonTwoDimensional", Format::kGeoJson, "[7.01, 47.01, 620.0]", "[7.01, 47.01]", "key 'features[0].geometry.coordinates[1]': a position of the path must be [longitude, latitude, height] (got 2 values)"},
    {"GeoJsonPositionNotArray", Format::kGeoJson, "[7.01, 47.01, 620.0]", "7", "key 'features[0].geometry.coordinates[1]': must be an array (got number)"},
    {"GeoJsonPolygonString", Format::kGeoJson, "[7.1, 47.0]", R"([7.1, "x"])", "key 'features[1].geometry.coordinates[0][1][1]': must be a number (got string)"},
    {"GeoJsonLatitudeOutOfRange", Format::kGeoJson, "[7.01, 47.01, 620.0]", "[7.01, 95, 620.0]", "point 1 of the path: latitude must be in [-90, 90] (got 95)"},
    {"GeoJsonHeightHuge", Format::kGeoJson, "[7.01, 47.01, 620.0]", "[7.01, 47.01, 1e308]", "point 1 of the path: altitude must be in [-1e+06, 1e+06] (got 1e+308)"},

    {"GpxNotXml", Format::kGpx, "<gpx", "<<gpx", "not XML"},
    {"GpxLatitudeWord", Format::kGpx, R"(lat="47.01")", R"(lat="abc")", "rtept 1: lat must be a finite number (got 'abc')"},
    {"GpxLatitudeEmpty", Format::kGpx, R"(lat="47.01")", R"(lat="")", "rtept 1: lat must be a finite number (got '')"},
    {"GpxLatitudeMissing", Format::kGpx, R"(lat="47.01")", "", "rtept 1: no lat attribute"},
    {"GpxLatitudeBeyondDouble", Format::kGpx, R"(lat="47.01")", R"(lat="1e999")", "rtept 1: lat must be a finite number (got '1e999')"},
    {"GpxElevationWord", Format::kGpx, "<ele>570</ele>", "<ele>abc</ele>", "rtept 1: ele must be a finite number (got 'abc')"},
    {"GpxElevationMissing", Format::kGpx, "<ele>570</ele>", "", "rtept 1: no <ele>"},
    {"GpxElevationNan", Format::kGpx, "<ele>570</ele>", "<ele>nan</ele>", "rtept 1: ele must be a finite number (got 'nan')"},
    {"GpxLatitudeOutOfRange", Format::kGpx, R"(lat="47.01")", R"(lat="95")", "point 1 of the path: latitude must be in [-90, 90] (got 95)"},
    {"GpxElevationHuge", Format::kGpx, "<ele>570</ele>", "<ele>1e308</ele>", "point 1 of the path: altitude must be in [-1e+06, 1e+06] (got 1e+308)"},
};
// clang-format on

INSTANTIATE_TEST_SUITE_P(Table, SpoiledSeed, ::testing::ValuesIn(kSpoiled),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace columba::mission
