// The in-memory grid: placement, bilinear heights and gradients, domain and nodata.

#include "columba/raster/elevation_grid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "columba/error.hpp"

namespace columba::raster {
namespace {

// A 3 x 4 grid placed north-up with 10-unit cells from corner (100, 530): centres at
// x = 105, 115, 125, 135 and y = 525, 515, 505 (row 0 is the northern one).
const GeoTransform kNorthUp{100.0, 530.0, 10.0, -10.0};

// Heights of f at every cell centre, row-major.
template <class F>
std::vector<double> tabulate(F f, const GeoTransform& g, std::size_t rows, std::size_t columns) {
  std::vector<double> h;
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < columns; ++c) {
      h.push_back(f(g.centre_x(static_cast<double>(c)), g.centre_y(static_cast<double>(r))));
    }
  }
  return h;
}

// Bilinear interpolation reproduces 1, x, y and x·y exactly, so this surface tests the
// interpolation and its gradient everywhere inside the grid.
double saddle(double x, double y) { return 2.0 + 0.5 * x - 0.25 * y + 0.01 * x * y; }

TEST(ElevationGrid, CellCentresFollowTheGeotransform) {
  const ElevationGrid grid(3, 4, tabulate(saddle, kNorthUp, 3, 4), kNorthUp);
  EXPECT_EQ(grid.rows(), 3u);
  EXPECT_EQ(grid.columns(), 4u);
  EXPECT_DOUBLE_EQ(grid.cell(0, 0), saddle(105.0, 525.0));
  EXPECT_DOUBLE_EQ(grid.cell(2, 3), saddle(135.0, 505.0));
  EXPECT_DOUBLE_EQ(*grid.height(105.0, 525.0), grid.cell(0, 0));
  EXPECT_DOUBLE_EQ(*grid.height(135.0, 505.0), grid.cell(2, 3));
  const Extent e = grid.extent();
  EXPECT_DOUBLE_EQ(e.x_min, 105.0);
  EXPECT_DOUBLE_EQ(e.x_max, 135.0);
  EXPECT_DOUBLE_EQ(e.y_min, 505.0);
  EXPECT_DOUBLE_EQ(e.y_max, 525.0);
}

TEST(ElevationGrid, BilinearHeightAndGradientBetweenCentres) {
  const ElevationGrid grid(3, 4, tabulate(saddle, kNorthUp, 3, 4), kNorthUp);
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{
           {107.5, 523.0}, {121.25, 509.0}, {135.0, 512.5}, {115.0, 515.0}, {130.0, 505.0}}) {
    const auto s = grid.sample(x, y);
    ASSERT_TRUE(s.has_value()) << x << ", " << y;
    EXPECT_NEAR(s->height, saddle(x, y), 1e-12);
    EXPECT_NEAR(s->dh_dx, 0.5 + 0.01 * y, 1e-12);
    EXPECT_NEAR(s->dh_dy, -0.25 + 0.01 * x, 1e-12);
  }
}

TEST(ElevationGrid, GradientMatchesFiniteDifferencesOnAGeneralSurface) {
  const GeoTransform unit{0.0, 0.0, 1.0, 1.0};
  const auto bumpy = [](double x, double y) { return std::sin(x) * std::cos(0.7 * y) + 0.1 * x; };
  const ElevationGrid grid(6, 6, tabulate(bumpy, unit, 6, 6), unit);
  const double x = 2.3;
  const double y = 3.8;
  const double step = 1e-6;
  const auto s = grid.sample(x, y);
  ASSERT_TRUE(s.has_value());
  EXPECT_NEAR(s->dh_dx, (*grid.height(x + step, y) - *grid.height(x - step, y)) / (2 * step), 1e-6);
  EXPECT_NEAR(s->dh_dy, (*grid.height(x, y + step) - *grid.height(x, y - step)) / (2 * step), 1e-6);
}

TEST(ElevationGrid, OutsideTheCentresHasNoHeight) {
  const ElevationGrid grid(3, 4, tabulate(saddle, kNorthUp, 3, 4), kNorthUp);
  EXPECT_TRUE(grid.contains(105.0, 505.0));
  EXPECT_FALSE(grid.contains(104.999, 515.0));
  EXPECT_FALSE(grid.contains(120.0, 525.001));
  EXPECT_FALSE(grid.contains(std::nan(""), 515.0));
  EXPECT_FALSE(grid.height(136.0, 515.0).has_value());
  EXPECT_FALSE(grid.sample(120.0, 504.0).has_value());
}

TEST(ElevationGrid, NodataCellsBlockTheirFourPatches) {
  auto heights = tabulate(saddle, kNorthUp, 3, 4);
  heights[1 * 4 + 1] = std::numeric_limits<double>::quiet_NaN();  // centre (115, 515)
  const ElevationGrid grid(3, 4, heights, kNorthUp);
  EXPECT_FALSE(grid.complete());
  EXPECT_TRUE(grid.is_nodata(1, 1));
  EXPECT_FALSE(grid.is_nodata(1, 2));
  EXPECT_FALSE(grid.height(110.0, 520.0).has_value());
  EXPECT_FALSE(grid.height(120.0, 510.0).has_value());
  // A patch not touching cell (1, 1) still interpolates.
  EXPECT_NEAR(*grid.height(130.0, 510.0), saddle(130.0, 510.0), 1e-12);
}

TEST(ElevationGrid, RejectsBadShapes) {
  EXPECT_THROW(ElevationGrid(1, 4, std::vector<double>(4, 0.0)), Error);
  EXPECT_THROW(ElevationGrid(2, 2, std::vector<double>(3, 0.0)), Error);
  EXPECT_THROW(ElevationGrid(2, 2, std::vector<double>(4, 0.0), GeoTransform{0, 0, 0.0, 1.0}),
               Error);
  EXPECT_THROW(
      ElevationGrid(2, 2, std::vector<double>(4, 0.0), GeoTransform{std::nan(""), 0, 1.0, 1.0}),
      Error);
}

}  // namespace
}  // namespace columba::raster
