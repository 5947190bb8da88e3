// uav_path over an elevation raster: a small GeoTIFF written here through GDAL, read back by the
// scenario, differentiated, and planned over by PSO.

#include <gdal.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "columba/error.hpp"
#include "columba/run.hpp"
#include "cost.hpp"
#include "gradient.hpp"
#include "least_squares.hpp"
#include "raster_terrain.hpp"
#include "report.hpp"
#include "test_support.hpp"
#include "uav_test_util.hpp"

namespace columba::uav {
namespace {

// A 41 × 41 north-up grid of 0.5 km cells whose centres span [0, 20] km in x and y, holding a hill
// of 3000 m at (10, 10) in metres; cell (row 0, column 0) sits at (0, 20). Nodata (-9999) at the
// cell centred on (1, 19).
constexpr int kCells = 41;
constexpr double kCell = 0.5;

double hill_metres(double x, double y) {
  return 3000 * std::exp(-((x - 10) * (x - 10) + (y - 10) * (y - 10)) / 8);
}

void write_hill(const std::filesystem::path& file) {
  GDALAllRegister();
  GDALDriverH driver = GDALGetDriverByName("GTiff");
  ASSERT_NE(driver, nullptr);
  GDALDatasetH dataset = GDALCreate(driver, file.c_str(), kCells, kCells, 1, GDT_Float32, nullptr);
  ASSERT_NE(dataset, nullptr);
  double transform[6] = {-kCell / 2, kCell, 0, 20 + kCell / 2, 0, -kCell};
  GDALSetGeoTransform(dataset, transform);
  GDALRasterBandH band = GDALGetRasterBand(dataset, 1);
  GDALSetRasterNoDataValue(band, -9999);
  std::vector<float> heights(kCells * kCells);
  for (int row = 0; row < kCells; ++row) {
    for (int column = 0; column < kCells; ++column) {
      heights[row * kCells + column] =
          static_cast<float>(hill_metres(column * kCell, 20 - row * kCell));
    }
  }
  heights[2 * kCells + 2] = -9999;  // centred on (1, 19)
  ASSERT_EQ(GDALRasterIO(band, GF_Write, 0, 0, kCells, kCells, heights.data(), kCells, kCells,
                         GDT_Float32, 0, 0),
            CE_None);
  GDALClose(dataset);
}

nlohmann::json raster_scenario() {
  return nlohmann::json::parse(R"({
    "name": "hill", "start": [2, 2, 0.5], "goal": [18, 18, 0.5],
    "terrain": {"raster": "hill.tif", "scale": 0.001},
    "threats": [{"x": 16, "y": 6, "radius": 1.5, "level": 50}],
    "weights": {"length": 0.4, "threat": 0.3, "altitude": 0.3},
    "waypoints": 5,
    "bounds": {"half_width": 8, "z_min": 0, "z_max": 2},
    "clearance": 0.1, "penalty": 1000
  })");
}

class RasterTerrainTest : public ::testing::Test {
 protected:
  void SetUp() override {
    write_hill(dir_ / "hill.tif");
    columba::test::write_file(dir_ / "hill.json", raster_scenario().dump());
  }
  Model load(const nlohmann::json& scenario) {
    columba::test::write_file(dir_ / "scenario.json", scenario.dump());
    return build_model(load_scenario_file(dir_ / "scenario.json"), std::nullopt);
  }
  std::string error_of(const nlohmann::json& scenario) {
    try {
      load(scenario);
    } catch (const Error& e) {
      EXPECT_TRUE(e.is_usage());
      return e.what();
    }
    ADD_FAILURE() << "no error";
    return {};
  }
  columba::test::TempDir dir_{"uav_raster"};
};

TEST_F(RasterTerrainTest, HeightsComeFromTheFileRelativeToTheScenario) {
  const Model m = load(raster_scenario());
  EXPECT_NEAR(m.terrain->height(10, 10), 3.0, 1e-6);
  EXPECT_NEAR(m.terrain->height(7.5, 12), hill_metres(7.5, 12) / 1000, 1e-6);
  const double between = (hill_metres(7.5, 12) + hill_metres(8, 12)) / 2000;  // bilinear
  EXPECT_NEAR(m.terrain->height(7.75, 12), between, 1e-6);
}

TEST_F(RasterTerrainTest, OffTheRasterIsAWallAboveEveryAltitude) {
  const Model m = load(raster_scenario());
  const double wall = 2 + 1;  // max(z_max, start z, goal z) + 1
  EXPECT_DOUBLE_EQ(m.terrain->height(23, 10), wall + 3);
  EXPECT_DOUBLE_EQ(m.terrain->height(1, 19), wall);  // next to the nodata cell
  EXPECT_FALSE(m.terrain->defined_at(1, 19));
  EXPECT_TRUE(m.terrain->defined_at(5, 5));
}

TEST_F(RasterTerrainTest, StraightLineOverTheHillIsInfeasible) {
  const Model m = load(raster_scenario());
  const nlohmann::json r = report(m, test::straight_line(m, 1).data());
  EXPECT_EQ(r["feasible"], false);
  EXPECT_LT(r["min_clearance"].get<double>(), 0);
}

TEST_F(RasterTerrainTest, PathOffTheRasterIsAViolation) {
  const Model m = load(raster_scenario());
  // One waypoint 8 km to the right of the track, where x > 20 is off the raster; high enough to
  // clear the terrain elsewhere.
  Vector x = test::straight_line(m, 1.9);
  x[m.waypoints + 4] = -8;
  Workspace& ws = thread_workspace(m);
  forward(m, x.data(), ws, false);
  bool off = false;
  for (int j = 0; j < m.check_count(); ++j) {
    if (!m.terrain->defined_at(ws.x[j], ws.y[j])) {
      off = true;
      EXPECT_GE(terrain_hinge(m, ws, j), 1 + m.clearance) << j;
    }
  }
  EXPECT_TRUE(off);
}

TEST_F(RasterTerrainTest, GradientAndJacobianMatchCentralDifferences) {
  const Model m = load(raster_scenario());
  std::mt19937_64 engine(21);
  std::uniform_real_distribution<double> u(0, m.track_length), v(-8, 8), h(0, 2);
  for (int trial = 0; trial < 5; ++trial) {
    Vector x(m.dimension());
    for (int i = 0; i < m.waypoints; ++i) {
      x[i] = u(engine);
      x[m.waypoints + i] = v(engine);
      x[2 * m.waypoints + i] = h(engine);
    }
    Vector g(m.dimension());
    cost_and_gradient(m, x.data(), g.data());
    const Eigen::Index rows = residual_count(m);
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> jacobian(rows,
                                                                                    m.dimension());
    Vector r(rows), r_plus(rows), r_minus(rows);
    residuals(m, x.data(), r.data(), jacobian.data());
    const double scale = std::max(g.lpNorm<Eigen::Infinity>(), 1.0);
    const double jacobian_scale = std::max(jacobian.lpNorm<Eigen::Infinity>(), 1.0);
    for (int i = 0; i < m.dimension(); ++i) {
      Vector plus = x, minus = x;
      plus[i] += 1e-6;
      minus[i] -= 1e-6;
      const double step = plus[i] - minus[i];
      EXPECT_NEAR(g[i], (cost(m, plus.data()) - cost(m, minus.data())) / step, 1e-6 * scale) << i;
      residuals(m, plus.data(), r_plus.data(), nullptr);
      residuals(m, minus.data(), r_minus.data(), nullptr);
      const Vector numeric = (r_plus - r_minus) / step;
      EXPECT_LE((jacobian.col(i) - numeric).lpNorm<Eigen::Infinity>(), 1e-6 * jacobian_scale) << i;
    }
  }
}

TEST_F(RasterTerrainTest, PsoPlansAFeasiblePathAroundTheHill) {
  const auto problem = columba::test::bundled_registry().make_problem(
      "uav_path", {{"scenario", (dir_ / "hill.json").string()}});
  const auto solver = columba::test::bundled_registry().make_solver(
      "pso", {{"population", 40}, {"iterations", 300}});
  RunSettings settings;
  settings.seed = 1;
  const Result result = run_solver(*problem, *solver, {}, settings);
  const nlohmann::json r = problem->report(result.best_x);
  EXPECT_EQ(r["feasible"], true) << r.dump();
  EXPECT_GT(r["min_clearance"].get<double>(), 0.1 - 1e-12);
}

TEST_F(RasterTerrainTest, ErrorsNameTheScenarioKeyAndFile) {
  auto missing = raster_scenario();
  missing["terrain"]["raster"] = "nowhere.tif";
  const std::string message = error_of(missing);
  EXPECT_NE(message.find("scenario.json': key 'terrain.raster': "), std::string::npos) << message;
  EXPECT_NE(message.find("nowhere.tif"), std::string::npos) << message;

  columba::test::write_file(dir_ / "garbage.tif", "not a raster");
  auto garbage = raster_scenario();
  garbage["terrain"]["raster"] = "garbage.tif";
  EXPECT_NE(error_of(garbage).find("garbage.tif"), std::string::npos);

  auto outside = raster_scenario();
  outside["start"] = {-3, 2, 0.5};
  EXPECT_NE(error_of(outside).find("key 'start': (-3, 2) lies outside the terrain raster"),
            std::string::npos);
  auto hole = raster_scenario();
  hole["goal"] = {1, 19, 0.5};
  EXPECT_NE(error_of(hole).find("key 'goal': (1, 19) lies outside the terrain raster"),
            std::string::npos);

  auto unknown = raster_scenario();
  unknown["terrain"]["alpha"] = 1;
  EXPECT_NE(error_of(unknown).find("key 'terrain.alpha': unknown key"), std::string::npos);
  auto zero_cell = raster_scenario();
  zero_cell["terrain"]["cell_size"] = {0.5, 0};
  EXPECT_NE(error_of(zero_cell).find("key 'terrain.cell_size': must not be 0"), std::string::npos);
}

TEST_F(RasterTerrainTest, OriginAndCellSizeOverrideTheGeotransform) {
  auto s = raster_scenario();
  s["terrain"]["origin"] = {-0.25 + 1, 20.25};  // the grid moved 1 km east
  s["terrain"]["cell_size"] = {0.5, -0.5};
  s["start"] = {3, 2, 0.5};
  const Model m = load(s);
  EXPECT_NEAR(m.terrain->height(11, 10), 3.0, 1e-6);
}

}  // namespace
}  // namespace columba::uav
