// LocalFrame and the geoid against PROJ's command-line cs2cs: the same library, but reached
// through its own tool and CRS definitions written out here, not through our code.

#include "columba/mission/geodesy.hpp"

#include <gmock/gmock.h>

#include <sstream>

#include "columba/error.hpp"
#include "mission_test_support.hpp"

namespace columba::mission {
namespace {

using columba::test::run_command;

// cs2cs's output for one "a b c" input line: three numbers.
std::array<double, 3> cs2cs(const std::string& from, const std::string& to, double a, double b,
                            double c) {
  std::ostringstream command;
  command.precision(17);
  command << "echo '" << a << ' ' << b << ' ' << c << "' | " << test::cs2cs() << " -f %.12f "
          << from << " +to " << to;
  const auto r = run_command(command.str());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::istringstream out(r.out);
  std::array<double, 3> v{};
  out >> v[0] >> v[1] >> v[2];
  return v;
}

#define REQUIRE_CS2CS()      \
  if (test::cs2cs().empty()) \
  GTEST_SKIP() << "cs2cs (Debian proj-bin) was not found at configure time"

const char* kAeqd = "+proj=aeqd +lat_0=46.95 +lon_0=7.45 +datum=WGS84 +units=km +no_defs +type=crs";

nlohmann::json aeqd_geo() {
  return {{"crs", kAeqd}, {"local_to_crs", {0.0, 1.0, 0.0, 0.0, 0.0, 1.0}}, {"altitude_m", 450.0}};
}

TEST(LocalFrame, AnAeqdOriginGivesTheLatitudesAndLongitudesOfCs2cs) {
  REQUIRE_CS2CS();
  const LocalFrame frame(aeqd_geo(), "test");
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(36, 42, 2.5),
                                   Eigen::Vector3d(-20, 5, 0.1), Eigen::Vector3d(90, 105, 12)}) {
    const Geodetic g = frame.to_geodetic(p);
    const auto expected = cs2cs("+proj=aeqd +lat_0=46.95 +lon_0=7.45 +datum=WGS84 +units=km",
                                "+proj=longlat +datum=WGS84", p.x(), p.y(), 0);
    EXPECT_NEAR(g.longitude_deg, expected[0], 1e-10) << p.transpose();
    EXPECT_NEAR(g.latitude_deg, expected[1], 1e-10) << p.transpose();
    EXPECT_EQ(g.amsl_m, 450.0 + 1000.0 * p.z());
    const Eigen::Vector3d back = frame.to_local(g);
    EXPECT_NEAR((back - p).norm(), 0, 1e-9) << p.transpose();  // 1 µm
  }
  // The origin is the origin, to a few units in the last place.
  EXPECT_DOUBLE_EQ(frame.to_geodetic({0, 0, 0}).latitude_deg, 46.95);
  EXPECT_DOUBLE_EQ(frame.to_geodetic({0, 0, 0}).longitude_deg, 7.45);
}

TEST(LocalFrame, ARasterFrameGoesThroughTheFilesCrs) {
  REQUIRE_CS2CS();
  const auto problem = test::example_problem("christmas_geo");
  const LocalFrame frame = frame_from_report(problem.report(test::weaving_path(problem)), "test");
  // The start (1, 0.5) km of the scenario is cell (column 200, row 100), which the GeoTIFF
  // places at E = 566710 + 200·5, N = 8842640 − 100·5 of GDA94 / MGA zone 48 (EPSG:28348).
  const Geodetic g = frame.to_geodetic({1.0, 0.5, 0.35});
  const auto expected = cs2cs("EPSG:28348", "EPSG:4326", 566710 + 1000.0, 8842640 - 500.0, 0);
  EXPECT_NEAR(g.latitude_deg, expected[0], 1e-9);  // EPSG:4326 is latitude first
  EXPECT_NEAR(g.longitude_deg, expected[1], 1e-9);
  EXPECT_NEAR(g.latitude_deg, -10.4737, 1e-3);  // 500 m south of gdalinfo's upper-left corner
  EXPECT_DOUBLE_EQ(g.amsl_m, 350.0);
}

TEST(Geoid, EllipsoidalHeightsAreThoseOfCs2csThroughEgm96) {
  REQUIRE_CS2CS();
  for (const auto& [lat, lon, h] :
       {std::array<double, 3>{50, 10, 100}, std::array<double, 3>{-10.48, 105.63, 250},
        std::array<double, 3>{46.95, 7.45, 2450}}) {
    const auto expected = cs2cs("EPSG:4326+5773", "EPSG:4979", lat, lon, h);
    const double ellipsoidal = ellipsoidal_height({lat, lon, h});
    EXPECT_NEAR(ellipsoidal, expected[2], 1e-3) << lat << ", " << lon;
    EXPECT_NEAR(amsl_from_ellipsoidal(lat, lon, ellipsoidal), h, 1e-9);
  }
}

TEST(LocalFrame, AMalformedGeoIsAUsageErrorNamingIt) {
  const auto message = [](const nlohmann::json& geo) {
    try {
      LocalFrame frame(geo, "run.json");
    } catch (const Error& e) {
      EXPECT_TRUE(e.is_usage());
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_THAT(message({{"crs", kAeqd}}), ::testing::HasSubstr("run.json: key 'geo': expected"));
  nlohmann::json singular = aeqd_geo();
  singular["local_to_crs"] = {0, 1, 2, 0, 2, 4};
  EXPECT_THAT(message(singular), ::testing::HasSubstr("local_to_crs is not invertible"));
  nlohmann::json unknown = aeqd_geo();
  unknown["crs"] = "+proj=nosuch";
  EXPECT_THAT(message(unknown), ::testing::HasSubstr("PROJ does not know the CRS '+proj=nosuch'"));
  nlohmann::json high = aeqd_geo();
  high["altitude_m"] = 1e308;
  EXPECT_THAT(message(high), ::testing::HasSubstr(
                                 "key 'geo': altitude_m must be in [-11000, 50000] (got 1e+308)"));
}

// A point the CRS cannot hold (the far side of the Earth in an orthographic view) is refused
// naming the point and the CRS.
TEST(LocalFrame, APointProjCannotTransformNamesItAndTheCrs) {
  const LocalFrame frame(
      {{"crs", "+proj=ortho +lat_0=0 +lon_0=0 +datum=WGS84 +units=km +no_defs +type=crs"},
       {"local_to_crs", {0, 1, 0, 0, 0, 1}},
       {"altitude_m", 0}},
      "run.json");
  try {
    frame.to_local({0, 180, 0});
    ADD_FAILURE() << "the far side was transformed";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("PROJ cannot transform latitude 0, longitude 180 to "
                                               "the local frame through the CRS '+proj=ortho"));
  }
}

}  // namespace
}  // namespace columba::mission
