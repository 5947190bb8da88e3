// Whole-segment checks (segment_peaks.hpp): the raster's highest point under a segment against a
// brute-force search, the default search on the analytic terrain, and a ridge and a threat's
// edge that a segment crosses between its samples: invisible to the samples, seen by the peaks.

#include <gdal.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <random>
#include <utility>

#include "columba/error.hpp"
#include "cost.hpp"
#include "raster_terrain.hpp"
#include "report.hpp"
#include "test_support.hpp"
#include "uav_test_util.hpp"

namespace columba::uav {
namespace {

// The rise z_g − z at fraction t of segment a → b.
double rise(const Terrain& terrain, const double* a, const double* b, double t) {
  return terrain.height(a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])) -
         (a[2] + t * (b[2] - a[2]));
}

// The largest rise over `steps` + 1 even points: at most the exact maximum.
double brute_force_highest(const Terrain& terrain, const double* a, const double* b, int steps) {
  double best = -std::numeric_limits<double>::infinity();
  for (int k = 0; k <= steps; ++k) best = std::max(best, rise(terrain, a, b, double(k) / steps));
  return best;
}

// 23 rows × 31 columns of random heights in [0, 2] km, north-up cells of 0.4 × 0.3 km, origin
// (1, 9): the centres span x in [1.2, 13.2], y in [2.25, 8.85]. With `hole`, the cell centred on
// (8.0, 5.55) is nodata.
RasterTerrain random_raster(std::uint64_t seed, bool hole = false) {
  std::mt19937_64 engine(seed);
  std::uniform_real_distribution<double> height(0, 2);
  std::vector<double> heights(23 * 31);
  for (double& h : heights) h = height(engine);
  if (hole) heights[11 * 31 + 17] = std::nan("");
  raster::GeoTransform transform{1.0, 9.0, 0.4, -0.3};
  return RasterTerrain(raster::ElevationGrid(23, 31, std::move(heights), transform), 4.0);
}

TEST(SegmentPeaks, RasterHighestPointIsTheMaximumOverTheSegment) {
  const RasterTerrain terrain = random_raster(3);
  std::mt19937_64 engine(4);
  // Ends anywhere over the raster (segments along a row or column too); altitudes in [0, 3].
  std::uniform_real_distribution<double> x(1.2, 13.2), y(2.25, 8.85), z(0, 3);
  for (int trial = 0; trial < 300; ++trial) {
    const double a[3] = {x(engine), y(engine), z(engine)};
    const double b[3] = {trial % 7 == 0 ? a[0] : x(engine), y(engine), z(engine)};
    const Terrain::SegmentPeak peak =
        terrain.highest_point(a, b, -std::numeric_limits<double>::infinity());
    ASSERT_GE(peak.t, 0.0);
    ASSERT_LE(peak.t, 1.0);
    const double found = rise(terrain, a, b, peak.t);
    const double sampled = brute_force_highest(terrain, a, b, 200000);
    // Exact: never below the samples, and above them by no more than the slope between them
    // allows (heights change by at most 2 km a cell, the altitude by 3 km a segment).
    EXPECT_GE(found, sampled - 1e-12) << trial;
    EXPECT_LE(found, sampled + 1e-3) << trial;
    // A floor below the maximum finds it still.
    const Terrain::SegmentPeak floored = terrain.highest_point(a, b, found - 0.5);
    EXPECT_NEAR(rise(terrain, a, b, floored.t), found, 1e-12) << trial;
  }
}

TEST(SegmentPeaks, TheWallIsSeenWhereASegmentCrossesIt) {
  const RasterTerrain terrain = random_raster(3, true);
  const auto infinity = std::numeric_limits<double>::infinity();
  // Across the nodata cell at (8.0, 5.55), both ends on the raster; and from the raster out.
  for (const auto& [a, b] : {std::pair{std::array{6.0, 5.0, 2.5}, std::array{10.0, 6.0, 2.5}},
                             std::pair{std::array{12.0, 5.0, 2.5}, std::array{15.0, 5.0, 2.5}}}) {
    const Terrain::SegmentPeak peak = terrain.highest_point(a.data(), b.data(), -infinity);
    EXPECT_GE(rise(terrain, a.data(), b.data(), peak.t), 4.0 - 2.5);  // the wall, 4 km
  }
}

TEST(SegmentPeaks, RasterBoundHoldsOverEveryRectangle) {
  const RasterTerrain terrain = random_raster(5);
  std::mt19937_64 engine(6);
  std::uniform_real_distribution<double> x(1.2, 13.2), y(2.25, 8.85), f(0, 1);
  for (int trial = 0; trial < 200; ++trial) {
    const double x0 = x(engine), x1 = x0 + (13.2 - x0) * f(engine);
    const double y0 = y(engine), y1 = y0 + (8.85 - y0) * f(engine);
    const double bound = terrain.bound_over(x0, x1, y0, y1);
    for (int k = 0; k < 50; ++k) {
      const double px = x0 + (x1 - x0) * f(engine), py = y0 + (y1 - y0) * f(engine);
      EXPECT_LE(terrain.height(px, py), bound) << trial;
    }
  }
  EXPECT_EQ(terrain.bound_over(0, 2, 3, 4), std::numeric_limits<double>::infinity());
}

TEST(SegmentPeaks, DefaultSearchFindsTheAnalyticTerrainsHighestPoint) {
  const Model m = test::bundled_model("map1");
  std::mt19937_64 engine(8);
  std::uniform_real_distribution<double> x(18, 90), y(20, 105), z(0, 4);
  for (int trial = 0; trial < 100; ++trial) {
    // Segments a few km long, as a path's are.
    const double a[3] = {x(engine), y(engine), z(engine)};
    const double b[3] = {a[0] + 4 * (x(engine) - 54) / 36, a[1] + 4 * (y(engine) - 62) / 42,
                         z(engine)};
    const Terrain::SegmentPeak peak =
        m.terrain->highest_point(a, b, -std::numeric_limits<double>::infinity());
    EXPECT_NEAR(rise(*m.terrain, a, b, peak.t), brute_force_highest(*m.terrain, a, b, 20000), 1e-6)
        << trial;
  }
}

// A raster of 0.1 km cells over [0, 20]² holding `metres(x, y)`.
void write_raster(const std::filesystem::path& file,
                  const std::function<double(double, double)>& metres) {
  constexpr int kCells = 201;
  constexpr double kCell = 0.1;
  GDALAllRegister();
  GDALDatasetH dataset = GDALCreate(GDALGetDriverByName("GTiff"), file.c_str(), kCells, kCells, 1,
                                    GDT_Float32, nullptr);
  ASSERT_NE(dataset, nullptr);
  double transform[6] = {-kCell / 2, kCell, 0, 20 + kCell / 2, 0, -kCell};
  GDALSetGeoTransform(dataset, transform);
  std::vector<float> heights(kCells * kCells);
  for (int row = 0; row < kCells; ++row)
    for (int column = 0; column < kCells; ++column)
      heights[row * kCells + column] = static_cast<float>(metres(column * kCell, 20 - row * kCell));
  ASSERT_EQ(GDALRasterIO(GDALGetRasterBand(dataset, 1), GF_Write, 0, 0, kCells, kCells,
                         heights.data(), kCells, kCells, GDT_Float32, 0, 0),
            CE_None);
  GDALClose(dataset);
}

class WholeSegmentTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // A wall 3 km high and 0.2 km thick across the track at x = 10, flat ground elsewhere.
    write_raster(dir_ / "wall.tif",
                 [](double x, double) { return std::abs(x - 10) <= 0.1 ? 3000.0 : 100.0; });
    write_raster(dir_ / "flat.tif", [](double, double) { return 100.0; });
  }
  // From (2, 10) to (18, 10) at 0.5 km with one waypoint at (6, 10): its second segment's
  // samples lie at x = 7.2, 9.6, 12, 14.4, 16.8, either side of the wall.
  nlohmann::json scenario(const std::string& raster) const {
    auto s = nlohmann::json::parse(R"({
      "name": "wall", "start": [2, 10, 0.5], "goal": [18, 10, 0.5],
      "threats": [], "weights": {"length": 0.5, "threat": 0.3, "altitude": 0.2},
      "waypoints": 1, "bounds": {"half_width": 5, "z_min": 0, "z_max": 4},
      "clearance": 0.1
    })");
    s["terrain"] = {{"raster", (dir_ / raster).string()}, {"scale", 0.001}};
    return s;
  }
  static nlohmann::json report_at_six(const Model& m) {
    const double x[3] = {4, 0, 0.5};  // u = 4 from the start, on the track, 0.5 km up
    return report(m, x);
  }
  columba::test::TempDir dir_{"uav_whole_segments"};
};

TEST_F(WholeSegmentTest, ARidgeBetweenTwoSamplesIsSeen) {
  auto s = scenario("wall.tif");
  const Model checked = test::model_of(s);
  EXPECT_TRUE(checked.whole_segments);  // a raster's default
  const nlohmann::json seen = report_at_six(checked);
  EXPECT_EQ(seen["feasible"], false);
  EXPECT_NEAR(seen["min_clearance"].get<double>(), 0.5 - 3.0, 1e-6);
  EXPECT_NEAR(seen["violation"].get<double>(), 3.0 + 0.1 - 0.5, 1e-6);
  s["whole_segments"] = false;  // the paper's check points only: the wall goes unseen
  const nlohmann::json missed = report_at_six(test::model_of(s));
  EXPECT_EQ(missed["feasible"], true);
}

TEST_F(WholeSegmentTest, AThreatsEdgeBetweenTwoSamplesIsSeen) {
  // A cylinder whose edge the segment clips over x in [10.38, 11.62], 2.15 km and more from
  // every sample.
  auto s = scenario("flat.tif");
  s["threats"] = {{{"x", 11.0}, {"y", 11.9}, {"radius", 2.0}, {"level", 1.0}}};
  const nlohmann::json seen = report_at_six(test::model_of(s));
  EXPECT_EQ(seen["feasible"], false);
  EXPECT_NEAR(seen["violation"].get<double>(), 2.0 - 1.9, 1e-9);
  s["whole_segments"] = false;
  EXPECT_EQ(report_at_six(test::model_of(s))["feasible"], true);
}

TEST_F(WholeSegmentTest, TheKeyIsABooleanOffOverTheAnalyticTerrain) {
  EXPECT_FALSE(test::bundled_model("map1").whole_segments);
  auto analytic = nlohmann::json::parse(bundled_map("map1"));
  analytic["whole_segments"] = true;
  EXPECT_TRUE(test::model_of(analytic).whole_segments);
  auto s = scenario("wall.tif");
  s["whole_segments"] = "yes";
  try {
    test::model_of(s);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_TRUE(e.is_usage());
    EXPECT_NE(std::string(e.what()).find("key 'whole_segments': must be true or false"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace columba::uav
