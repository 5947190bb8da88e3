// The problem's declaration: bounds, options, report fields, the bundled terrain and bad files.

#include <gtest/gtest.h>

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

TEST(SpsoProblem, ReportsEveryTermAndThePath) {
  const auto problem = make_spso(nullptr);
  const Vector x = (problem->bounds().lower + problem->bounds().upper) / 2.0;
  const nlohmann::json r = problem->report(x);
  for (const char* key : {"cost", "length_cost", "threat_cost", "altitude_cost",
                          "smoothness_cost", "feasible", "path_length", "path"}) {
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
