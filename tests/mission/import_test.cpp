// import_mission(): a mission file back to the decision vector, its refusals, and resampling.

#include "columba/mission/import.hpp"

#include <gmock/gmock.h>

#include "columba/error.hpp"
#include "mission_test_support.hpp"

namespace columba::mission {
namespace {

using columba::test::TempDir;
using ::testing::HasSubstr;

TEST(Resample, PointsAtEqualArcLengthAlongThePolyline) {
  // Length 6: the interior points at arc 2 and 4 are (2, 0, 0) and (3, 1, 0).
  const std::vector<Eigen::Vector3d> line{{0, 0, 0}, {3, 0, 0}, {3, 3, 0}};
  const auto points = resample_interior(line, 2);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_NEAR((points[0] - Eigen::Vector3d(2, 0, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((points[1] - Eigen::Vector3d(3, 1, 0)).norm(), 0, 1e-15);
  // Three points on one straight segment of length 4, climbing: at 1, 2, 3.
  const auto climb = resample_interior({{0, 0, 0}, {0, 0, 4}}, 3);
  EXPECT_EQ(climb[1], Eigen::Vector3d(0, 0, 2));
}

class Import : public ::testing::Test {
 protected:
  Import()
      : problem_(test::example_problem("map1_geo")),
        x_(test::weaving_path(problem_)),
        mission_(mission_from_report(problem_.report(x_), "test")) {}
  std::filesystem::path write(const Mission& m, Format format, AltitudeReference ref) {
    ExportOptions options;
    options.altitude = ref;
    const auto file = dir_ / (std::string("m") + extension(format));
    write_mission(m, format, options, file);
    return file;
  }
  uav::UavPathProblem problem_;
  Vector x_;
  Mission mission_;
  TempDir dir_{"mission_import"};
};

TEST_F(Import, AMissionAboveTerrainScoresTheCostOfItsPath) {
  // Heights above terrain go back through the problem's report ("ground"): the whole route
  // `evaluate --mission` takes.
  const auto file = write(mission_, Format::kPlan, AltitudeReference::kTerrain);
  const Vector x = import_mission(problem_, file, Format::kPlan, {});
  ASSERT_EQ(x.size(), x_.size());
  EXPECT_LT((x - x_).cwiseAbs().maxCoeff(), 1e-5);  // 1 cm in km
  EXPECT_NEAR(problem_.evaluate(x), problem_.evaluate(x_), 1e-6 * problem_.evaluate(x_));
}

TEST_F(Import, AnotherWaypointCountIsRefusedUnlessResampled) {
  Mission fewer = mission_;
  fewer.path.erase(fewer.path.begin() + 3, fewer.path.begin() + 8);  // 25 waypoints, not 30
  const auto file = write(fewer, Format::kGpx, AltitudeReference::kAmsl);
  try {
    import_mission(problem_, file, Format::kGpx, {});
    FAIL();
  } catch (const Error& e) {
    EXPECT_TRUE(e.is_usage());
    EXPECT_THAT(e.what(),
                HasSubstr("has 25 waypoints between start and goal, problem 'uav_path' 30"));
    EXPECT_THAT(e.what(), HasSubstr("--resample"));
    EXPECT_THAT(e.what(), HasSubstr("--problem-opt waypoints=25"));
  }
  ImportSettings resample;
  resample.resample = true;
  const Vector x = import_mission(problem_, file, Format::kGpx, resample);
  EXPECT_EQ(x.size(), x_.size());
  EXPECT_TRUE(std::isfinite(problem_.evaluate(x)));
}

TEST_F(Import, EndpointsAwayFromStartAndGoalAreRefused) {
  Mission moved = mission_;
  moved.path.back().position.latitude_deg += 1e-4;  // about 11 m north of the goal
  const auto file = write(moved, Format::kKml, AltitudeReference::kAmsl);
  try {
    import_mission(problem_, file, Format::kKml, {});
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("its goal lies 11."));
    EXPECT_THAT(e.what(), HasSubstr("--endpoint-tolerance"));
  }
  ImportSettings loose;
  loose.endpoint_tolerance_m = 20;
  EXPECT_NO_THROW(import_mission(problem_, file, Format::kKml, loose));
}

TEST_F(Import, MalformedFilesNameTheFileAndTheFault) {
  const auto expect = [&](const std::string& name, const std::string& text, Format format,
                          const std::string& fragment) {
    const auto file = dir_ / name;
    columba::test::write_file(file, text);
    try {
      read_mission(file, format);
      ADD_FAILURE() << name << " was read";
    } catch (const Error& e) {
      EXPECT_TRUE(e.is_usage()) << e.what();
      EXPECT_THAT(e.what(), HasSubstr(file.string()));
      EXPECT_THAT(e.what(), HasSubstr(fragment));
    }
  };
  expect("a.plan", "{\"fileType\": \"Fence\"}", Format::kPlan,
         "key 'fileType': must be \"Plan\", a QGroundControl plan");
  expect(
      "b.plan",
      "{\"fileType\": \"Plan\", \"mission\": {\"items\": [], \"plannedHomePosition\": [1, 2, 3]}}",
      Format::kPlan, "at least a start and a goal");
  expect("c.waypoints", "QGC WPL 110\n0\t1\t0\t16\t0\t0\t0\t0\t1\t2\n", Format::kWpl,
         "c.waypoints': line 2: expected 12 fields");
  expect("d.waypoints", "hello\n", Format::kWpl, "expected the header 'QGC WPL 110'");
  expect("e.waypoints",
         "QGC WPL 110\n1\t0\t7\t16\t0\t0\t0\t0\t1\t2\t3\t1\n2\t0\t7\t16\t0\t0\t0\t0\t1\t2\t3\t1\n",
         Format::kWpl, "line 2: FRAME: MAV_FRAME 7 is not a global frame");
  expect("f.geojson", "{\"type\": \"FeatureCollection\", \"features\": []}", Format::kGeoJson,
         "holds no LineString");
  expect("g.kml", "not xml", Format::kKml, "LIBKML driver cannot open it");
}

}  // namespace
}  // namespace columba::mission
