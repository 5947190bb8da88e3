// The problem's declaration: bounds, options, report fields, the bundled terrain and bad files.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "columba/error.hpp"
#include "spso_test_terrain.hpp"
#include "test_support.hpp"

namespace columba::spso::test {
namespace {

std::string error_of(const nlohmann::json& options) {
  try {
    make_spso(options);
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "spso_uav accepted " << options.dump();
  return {};
}

TEST(SpsoProblem, DeclaresTheBenchmarksBounds) {
  const auto problem = make_spso(nullptr);
  EXPECT_EQ(problem->name(), "spso_uav");
  EXPECT_TRUE(problem->may_return_infinity());
  ASSERT_EQ(problem->dimension(), 30);
  const Bounds& b = problem->bounds();
  for (Eigen::Index i = 0; i < 10; ++i) {
    EXPECT_EQ(b.lower[i], 1.0);
    EXPECT_EQ(b.upper[i], 1045.0);
    EXPECT_EQ(b.lower[10 + i], 1.0);
    EXPECT_EQ(b.upper[10 + i], 879.0);
    EXPECT_EQ(b.lower[20 + i], 100.0);
    EXPECT_EQ(b.upper[20 + i], 200.0);
  }
  EXPECT_NE(problem->extra_info().find("ChrismasTerrain.tif (1045 x 879)"), std::string::npos)
      << problem->extra_info();
  EXPECT_EQ(make_spso({{"nodes", 4}})->dimension(), 12);
}

// SPSO_MAIN.m's box: r in [0, 2·|start − goal| / n], psi within 45 degrees of level, phi within
// 45 degrees of atan2(700, 600).
TEST(SpsoProblem, TheSphericalEncodingHasTheBenchmarksBox) {
  const auto problem = make_spso({{"encoding", "spherical"}});
  const Bounds& b = problem->bounds();
  const double phi0 = std::atan2(700.0, 600.0);
  EXPECT_EQ(b.lower[0], 0.0);
  EXPECT_DOUBLE_EQ(b.upper[9], 2.0 * std::sqrt(600.0 * 600.0 + 700.0 * 700.0) / 10.0);
  EXPECT_DOUBLE_EQ(b.lower[10], -std::numbers::pi / 4);
  EXPECT_DOUBLE_EQ(b.upper[19], std::numbers::pi / 4);
  EXPECT_DOUBLE_EQ(b.lower[20], phi0 - std::numbers::pi / 4);
  EXPECT_DOUBLE_EQ(b.upper[29], phi0 + std::numbers::pi / 4);
}

// Node 1 is 100 east of the start (phi is measured from the y-axis); node 2 climbs at 45 degrees
// and is clipped to z_max = 200; node 3 runs 2000 east and is clipped to the last column.
TEST(SpsoProblem, SphericalStepsAreChainedAndClipped) {
  const double q = std::numbers::pi / 4;
  const double east = std::numbers::pi / 2;
  const Vector spherical = nodes({100, 80, 2000}, {0, q, 0}, {east, east, east});
  const auto problem = make_spso({{"encoding", "spherical"}, {"nodes", 3}});
  const nlohmann::json path = problem->report(spherical).at("path");
  ASSERT_EQ(path.size(), 5u);
  EXPECT_EQ(path[1][0].get<double>(), 300.0);
  EXPECT_NEAR(path[1][1].get<double>(), 100.0, 1e-12);
  EXPECT_EQ(path[2][0].get<double>(), 300.0 + 80.0 * std::cos(q));
  EXPECT_EQ(path[3][0].get<double>(), 1045.0);
  // The same nodes given as Cartesian, heights above ground 150, 200 (clipped) and 200.
  const Vector cartesian =
      nodes({path[1][0].get<double>(), path[2][0].get<double>(), path[3][0].get<double>()},
            {path[1][1].get<double>(), path[2][1].get<double>(), path[3][1].get<double>()},
            {150.0, 200.0, 200.0});
  EXPECT_EQ(make_spso({{"nodes", 3}})->report(cartesian).at("path"), path);
}

TEST(SpsoProblem, ReportsEveryTermAndThePath) {
  const auto problem = make_spso(nullptr);
  const Vector x = (problem->bounds().lower + problem->bounds().upper) / 2.0;
  const nlohmann::json r = problem->report(x);
  for (const char* key : {"cost", "length_cost", "threat_cost", "altitude_cost", "smoothness_cost",
                          "feasible", "path_length", "path"}) {
    EXPECT_TRUE(r.contains(key)) << key;
  }
  ASSERT_EQ(r.at("path").size(), 12u);
  EXPECT_EQ(r.at("path")[0][0].get<double>(), 200.0);
  EXPECT_EQ(r.at("path")[11][1].get<double>(), 800.0);
}

TEST(SpsoProblem, AMissingTerrainNamesTheFile) {
  const columba::test::TempDir dir("spso_missing");
  const std::string message = error_of({{"terrain", (dir / "absent.tif").string()}});
  EXPECT_NE(message.find("absent.tif"), std::string::npos) << message;
  EXPECT_NE(message.find("No such file"), std::string::npos) << message;
}

TEST(SpsoProblem, ATextFileIsRefused) {
  const columba::test::TempDir dir("spso_text");
  columba::test::write_file(dir / "terrain.txt", "not a raster\n");
  const std::string message = error_of({{"terrain", (dir / "terrain.txt").string()}});
  EXPECT_NE(message.find("terrain.txt"), std::string::npos) << message;
  EXPECT_NE(message.find("not recognized"), std::string::npos) << message;
}

TEST(SpsoProblem, ATerrainTooSmallForTheGoalIsRefused) {
  const columba::test::TempDir dir("spso_small");
  write_terrain(dir / "small.tif", 500, 500, [](int, int) { return 0.0F; });
  const std::string message = error_of({{"terrain", (dir / "small.tif").string()}});
  EXPECT_NE(message.find("goal (800"), std::string::npos) << message;
  EXPECT_NE(message.find("small.tif"), std::string::npos) << message;
}

TEST(SpsoProblem, UnknownHeightsListTheChoices) {
  const std::string message = error_of({{"heights", "float"}});
  EXPECT_NE(message.find("octave_imread"), std::string::npos) << message;
}

}  // namespace
}  // namespace columba::spso::test
