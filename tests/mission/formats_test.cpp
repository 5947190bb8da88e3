// Every format: written from a report, read back, and back in the local frame within 1 cm of
// every vertex; the .plan key by key against QGroundControl's documented format; the KML,
// GeoJSON and GPX files opened by GDAL's own ogrinfo.

#include "columba/mission/formats.hpp"

#include <gmock/gmock.h>

#include <regex>
#include <sstream>

#include "columba/error.hpp"
#include "columba/mission/import.hpp"
#include "mission_test_support.hpp"

namespace columba::mission {
namespace {

using columba::test::read_file;
using columba::test::run_command;
using columba::test::TempDir;
using ::testing::HasSubstr;

constexpr double kCentimetre = 1e-5;  // in km

struct Case {
  std::string scenario;
  Format format;
  std::optional<AltitudeReference> altitude;
};

std::string name_of(const ::testing::TestParamInfo<Case>& info) {
  return info.param.scenario + "_" + to_string(info.param.format) + "_" +
         (info.param.altitude ? to_string(*info.param.altitude) : "default");
}

class RoundTrip : public ::testing::TestWithParam<Case> {};

// The ground under local points, straight from the model's terrain: an independent route from
// the one `evaluate --mission` takes (through the problem's report).
GroundFunction terrain_of(const uav::Model& m) {
  return [&m](const std::vector<Eigen::Vector3d>& points) {
    std::vector<double> z;
    for (const auto& p : points) z.push_back(m.terrain->height(p.x(), p.y()));
    return z;
  };
}

TEST_P(RoundTrip, EveryVertexComesBackWithinOneCentimetre) {
  const Case& c = GetParam();
  const auto problem = test::example_problem(c.scenario);
  const nlohmann::json report = problem.report(test::weaving_path(problem));
  const Mission mission = mission_from_report(report, "test");
  ExportOptions options;
  options.altitude = c.altitude;
  const TempDir dir("mission_round_trip");
  const auto file = dir / (std::string("m") + extension(c.format));
  write_mission(mission, c.format, options, file);
  const ImportedPath read = read_mission(file, c.format);
  const LocalFrame frame = frame_from_report(report, "test");
  const auto local = local_vertices(read, frame, terrain_of(problem.model()), file.string());
  const auto expected = test::vertices_of(report);
  ASSERT_EQ(local.size(), expected.size());
  for (std::size_t j = 0; j < local.size(); ++j) {
    EXPECT_LT((local[j] - expected[j]).head<2>().norm(), kCentimetre) << "vertex " << j;
    EXPECT_LT(std::abs(local[j].z() - expected[j].z()), kCentimetre) << "vertex " << j;
  }
}

std::vector<Case> every_case() {
  std::vector<Case> cases;
  for (const std::string scenario : {"map1_geo", "christmas_geo"}) {
    for (const Format f : {Format::kPlan, Format::kWpl})
      for (const auto ref :
           {AltitudeReference::kAmsl, AltitudeReference::kHome, AltitudeReference::kTerrain})
        cases.push_back({scenario, f, ref});
    cases.push_back({scenario, Format::kKml, AltitudeReference::kAmsl});
    cases.push_back({scenario, Format::kKml, AltitudeReference::kTerrain});
    cases.push_back({scenario, Format::kGeoJson, std::nullopt});
    cases.push_back({scenario, Format::kGpx, std::nullopt});
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(AllFormats, RoundTrip, ::testing::ValuesIn(every_case()), name_of);

class Written : public ::testing::Test {
 protected:
  Written()
      : problem_(test::example_problem("map1_geo")),
        report_(problem_.report(test::weaving_path(problem_))),
        mission_(mission_from_report(report_, "test")) {}
  std::filesystem::path write(Format format, const ExportOptions& options = {}) {
    const auto file = dir_ / (std::string("m") + extension(format));
    write_mission(mission_, format, options, file);
    return file;
  }
  uav::UavPathProblem problem_;
  nlohmann::json report_;
  Mission mission_;
  TempDir dir_{"mission_written"};
};

// docs.qgroundcontrol.com, "Plan File Format": the keys and values a plan must hold.
TEST_F(Written, ThePlanHoldsQGroundControlsKeysOneByOne) {
  ExportOptions options;
  options.altitude = AltitudeReference::kHome;
  options.firmware = "ardupilot";
  options.vehicle = "fixed_wing";
  options.cruise_speed = 22;
  options.hover_speed = 4;
  options.acceptance_radius_m = 7.5;
  const nlohmann::json plan = nlohmann::json::parse(read_file(write(Format::kPlan, options)));
  EXPECT_EQ(plan["fileType"], "Plan");
  EXPECT_EQ(plan["version"], 1);
  EXPECT_EQ(plan["groundStation"], "Columba");
  const auto& m = plan["mission"];
  EXPECT_EQ(m["version"], 2);
  EXPECT_EQ(m["firmwareType"], 3);  // MAV_AUTOPILOT_ARDUPILOTMEGA
  EXPECT_EQ(m["vehicleType"], 1);   // MAV_TYPE_FIXED_WING
  EXPECT_EQ(m["cruiseSpeed"], 22.0);
  EXPECT_EQ(m["hoverSpeed"], 4.0);
  const Vertex& start = mission_.path.front();
  EXPECT_EQ(m["plannedHomePosition"],
            nlohmann::json(
                {start.position.latitude_deg, start.position.longitude_deg, start.ground_amsl_m}));
  const auto& items = m["items"];
  ASSERT_EQ(items.size(), mission_.path.size());  // take-off at P_0, then P_1 .. P_{W+1}
  for (std::size_t i = 0; i < items.size(); ++i) {
    const auto& item = items[i];
    EXPECT_EQ(item["type"], "SimpleItem");
    EXPECT_EQ(item["command"], i == 0 ? 22 : 16);
    EXPECT_EQ(item["frame"], 3);  // MAV_FRAME_GLOBAL_RELATIVE_ALT
    EXPECT_EQ(item["autoContinue"], true);
    EXPECT_EQ(item["doJumpId"], i + 1);
    ASSERT_EQ(item["params"].size(), 7u);
    EXPECT_EQ(item["params"][1], i == 0 ? 0.0 : 7.5);  // acceptance radius of a waypoint
    EXPECT_TRUE(item["params"][3].is_null());          // yaw left to the vehicle (QGC's NaN)
    const Vertex& v = mission_.path[i];
    EXPECT_EQ(item["params"][4], v.position.latitude_deg);
    EXPECT_EQ(item["params"][5], v.position.longitude_deg);
    EXPECT_DOUBLE_EQ(item["params"][6].get<double>(), v.position.amsl_m - start.ground_amsl_m);
  }
  const auto& fence = plan["geoFence"];
  EXPECT_EQ(fence["version"], 2);
  EXPECT_EQ(fence["polygons"], nlohmann::json::array());
  ASSERT_EQ(fence["circles"].size(), 3u);  // map1's three threats
  for (const auto& c : fence["circles"]) {
    EXPECT_EQ(c["version"], 1);
    EXPECT_EQ(c["inclusion"], false);
    EXPECT_EQ(c["circle"]["center"].size(), 2u);
  }
  EXPECT_EQ(fence["circles"][1]["circle"]["radius"], 10000.0);  // threat 2: radius 10 km
  EXPECT_EQ(plan["rallyPoints"]["version"], 2);
  EXPECT_EQ(plan["rallyPoints"]["points"][0].size(), 3u);
}

TEST_F(Written, ThePlanFramesFollowTheAltitudeReference) {
  for (const auto& [ref, frame] :
       {std::pair{AltitudeReference::kAmsl, 0}, std::pair{AltitudeReference::kHome, 3},
        std::pair{AltitudeReference::kTerrain, 10}}) {
    ExportOptions options;
    options.altitude = ref;
    const nlohmann::json plan = nlohmann::json::parse(read_file(write(Format::kPlan, options)));
    const auto& wp = plan["mission"]["items"][5];
    EXPECT_EQ(wp["frame"], frame);
    EXPECT_DOUBLE_EQ(wp["params"][6].get<double>(), mission_.height(mission_.path[5], ref));
  }
  // Terrain heights are the problem's own terrain under the vertex, exactly.
  const auto& p = report_["waypoints"][4];
  const double ground = problem_.model().terrain->height(p[0].get<double>(), p[1].get<double>());
  EXPECT_DOUBLE_EQ(mission_.height(mission_.path[5], AltitudeReference::kTerrain),
                   1000.0 * (p[2].get<double>() - ground));
}

TEST_F(Written, TheWplFileIsQgcWpl110WithHomeFirst) {
  ExportOptions options;
  options.altitude = AltitudeReference::kTerrain;
  std::istringstream lines(read_file(write(Format::kWpl, options)));
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "QGC WPL 110");
  std::vector<std::vector<std::string>> rows;
  while (std::getline(lines, line)) {
    std::vector<std::string> fields;
    std::istringstream in(line);
    for (std::string f; std::getline(in, f, '\t');) fields.push_back(f);
    EXPECT_EQ(fields.size(), 12u) << line;
    rows.push_back(fields);
  }
  ASSERT_EQ(rows.size(), mission_.path.size() + 1);
  EXPECT_EQ(rows[0][0], "0");
  EXPECT_EQ(rows[0][1], "1");   // current
  EXPECT_EQ(rows[0][2], "0");   // home in AMSL
  EXPECT_EQ(rows[1][3], "22");  // take-off
  EXPECT_EQ(rows[1][2], "10");  // terrain frame
  EXPECT_EQ(rows[2][3], "16");
  EXPECT_EQ(std::stod(rows[0][10]), mission_.home.amsl_m);
}

TEST_F(Written, GeojsonAndGpxRefuseAnotherAltitudeReference) {
  ExportOptions options;
  options.altitude = AltitudeReference::kTerrain;
  EXPECT_THROW(write(Format::kGeoJson, options), Error);
  EXPECT_THROW(write(Format::kGpx, options), Error);
  options.altitude = AltitudeReference::kHome;
  try {
    write(Format::kKml, options);
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("KML has no altitude mode relative to home"));
  }
}

// ogrinfo's WKT of the file's LineString: "LINESTRING Z (lon lat h, ...)".
// (GDAL's GPX driver reads <ele> as Z under --config GPX_ELE_AS_25D YES; the others ignore it.)
std::vector<std::array<double, 3>> ogr_line(const std::filesystem::path& file,
                                            const std::string& layer) {
  const auto r =
      run_command(test::ogrinfo() + " -ro -al -q -geom=ISO_WKT --config GPX_ELE_AS_25D YES " +
                  file.string() + " " + layer);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::smatch match;
  std::vector<std::array<double, 3>> points;
  if (!std::regex_search(r.out, match, std::regex(R"(LINESTRING Z \(([^)]*)\))"))) {
    ADD_FAILURE() << "no 3-D LineString in ogrinfo's output:\n" << r.out;
    return points;
  }
  std::istringstream in(match[1].str());
  for (std::string point; std::getline(in, point, ',');) {
    std::istringstream p(point);
    std::array<double, 3> v{};
    p >> v[0] >> v[1] >> v[2];
    points.push_back(v);
  }
  return points;
}

TEST_F(Written, GdalsOgrinfoReadsTheSameCoordinates) {
  if (test::ogrinfo().empty())
    GTEST_SKIP() << "ogrinfo (Debian gdal-bin) was not found at configure time";
  struct Reading {
    Format format;
    std::string layer;
  };
  for (const Reading& r : {Reading{Format::kKml, ""}, Reading{Format::kGeoJson, ""},
                           Reading{Format::kGpx, "routes"}}) {
    const auto points = ogr_line(write(r.format), r.layer);
    ASSERT_EQ(points.size(), mission_.path.size()) << to_string(r.format);
    for (std::size_t j = 0; j < points.size(); ++j) {
      const Geodetic& g = mission_.path[j].position;
      // ogrinfo prints 15 significant digits: 1e-9 degrees is 0.1 mm.
      EXPECT_NEAR(points[j][0], g.longitude_deg, 1e-9) << to_string(r.format) << " vertex " << j;
      EXPECT_NEAR(points[j][1], g.latitude_deg, 1e-9) << to_string(r.format) << " vertex " << j;
      const double h = r.format == Format::kGeoJson ? ellipsoidal_height(g) : g.amsl_m;
      EXPECT_NEAR(points[j][2], h, 1e-6) << to_string(r.format) << " vertex " << j;
    }
  }
}

TEST(MissionFromReport, AReportWithoutGeoIsRefusedNamingTheKeyToAdd) {
  const auto scenario = uav::parse_scenario(
      read_file(test::source_dir() / "problems/uav_path/maps/map1.json"), "map1");
  const uav::UavPathProblem problem(uav::build_model(scenario, std::nullopt), true);
  try {
    mission_from_report(problem.report(test::weaving_path(problem)), "problem 'uav_path'");
    FAIL();
  } catch (const Error& e) {
    EXPECT_TRUE(e.is_usage());
    EXPECT_THAT(e.what(),
                HasSubstr("\"geo\": {\"origin\": [latitude_deg, longitude_deg, altitude_m]}"));
  }
}

}  // namespace
}  // namespace columba::mission
