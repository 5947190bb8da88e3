#pragma once
// Elevation rasters: a grid of heights placed in the world plane, read from any raster file GDAL
// reads (GeoTIFF, ASCII grid, ...), with bilinear heights and their gradient between cell centres.
//
// This is a static library (`columba_raster`, Columba::raster in the installed package) that
// problem plugins link; it is not a plugin. The readers load GDAL on the first read.
//
//   columba::raster::RasterOptions options;
//   options.scale = 0.001;                                   // metres to km
//   const auto grid = columba::raster::read_elevation_grid("dem.tif", options);
//   if (auto s = grid.sample(x, y)) use(s->height, s->dh_dx, s->dh_dy);
//   else /* outside the grid or next to a nodata cell */;
//
// Everything here is immutable after construction, so one grid may be shared by many threads.

#include <array>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <vector>

namespace columba::raster {

// Where the grid lies in the world plane, in GDAL's geotransform convention without rotation:
// (origin_x, origin_y) is the outer corner of cell (row 0, column 0), and cell (r, c) covers
// x in [origin_x + c·cell_width, origin_x + (c+1)·cell_width] and
// y in [origin_y + r·cell_height, origin_y + (r+1)·cell_height].
// A north-up GeoTIFF has cell_height < 0 (row 0 is the northern edge). A file without a
// geotransform gets GDAL's default: origin (0, 0), cells 1 × 1, y growing with the row.
// Each cell's height sits at its centre.
struct GeoTransform {
  double origin_x = 0.0;
  double origin_y = 0.0;
  double cell_width = 1.0;
  double cell_height = 1.0;

  // World coordinates of the centre of cell (row, column).
  double centre_x(double column) const { return origin_x + (column + 0.5) * cell_width; }
  double centre_y(double row) const { return origin_y + (row + 0.5) * cell_height; }
};

// An axis-aligned rectangle of the world plane.
struct Extent {
  double x_min = 0.0;
  double x_max = 0.0;
  double y_min = 0.0;
  double y_max = 0.0;
};

// The bilinear height at a point and its partial derivatives in world units.
struct Sample {
  double height = 0.0;
  double dh_dx = 0.0;
  double dh_dy = 0.0;
};

class ElevationGrid {
 public:
  // A grid from heights in row-major order (heights[row·columns + column]); NaN marks a nodata
  // cell. Throws columba::Error when the sizes disagree, the grid has fewer than 2 × 2 cells
  // (bilinear heights need four centres), a cell size is zero, or the transform is not finite.
  ElevationGrid(std::size_t rows, std::size_t columns, std::vector<double> heights,
                GeoTransform transform = {});

  std::size_t rows() const { return rows_; }
  std::size_t columns() const { return columns_; }
  const GeoTransform& transform() const { return transform_; }

  // The stored height of a cell (NaN for nodata), indices from 0; no bounds check beyond assert.
  double cell(std::size_t row, std::size_t column) const {
    assert(row < rows_ && column < columns_);
    return heights_[row * columns_ + column];
  }
  bool is_nodata(std::size_t row, std::size_t column) const {
    return std::isnan(cell(row, column));
  }
  // True when no cell is nodata, so sample() never fails inside the grid.
  bool complete() const { return complete_; }

  // (x, y) in grid coordinates, where cell centres sit on the integers: the centre of cell
  // (row r, column c) is {c, r}.
  struct GridPoint {
    double column, row;
  };
  GridPoint grid_point(double x, double y) const {
    return {(x - transform_.origin_x) / transform_.cell_width - 0.5,
            (y - transform_.origin_y) / transform_.cell_height - 0.5};
  }

  // The rectangle spanned by the cell centres, where bilinear heights are defined: half a cell
  // narrower on every side than the raster's footprint.
  Extent extent() const;
  // True when (x, y) lies in extent() (edges included).
  bool contains(double x, double y) const;

  // The bilinear height between the four cell centres around (x, y). Nullopt outside contains()
  // or when any of those four cells is nodata (so a point near a hole is never silently filled).
  std::optional<double> height(double x, double y) const;
  // The same height with its gradient. On a line through cell centres the gradient is the
  // one-sided one of the patch towards increasing column and row index (the last patch at the far
  // edges), so it is always the derivative of a real bilinear patch.
  std::optional<Sample> sample(double x, double y) const;

 private:
  struct Patch {
    std::size_t row;
    std::size_t column;
    double t;  // fraction towards column + 1
    double s;  // fraction towards row + 1
  };
  std::optional<Patch> locate(double x, double y) const;

  std::size_t rows_;
  std::size_t columns_;
  std::vector<double> heights_;
  GeoTransform transform_;
  bool complete_;
};

// How to read a raster file. Heights are raw · band scale + band offset (the file's own unit
// scaling, 1 and 0 when it declares none), then · scale + offset (this struct's, e.g. to convert
// metres to kilometres).
struct RasterOptions {
  // 1-based band number, as GDAL counts.
  int band = 1;
  double scale = 1.0;
  double offset = 0.0;
  // Override the file's placement: the outer corner of cell (0, 0) and the (width, height) of a
  // cell, taken literally (a negative height means row 0 is the northern edge).
  std::optional<std::array<double, 2>> origin;
  std::optional<std::array<double, 2>> cell_size;
  // Raw value that marks a missing cell, overriding the band's declared nodata value. NaN cells
  // are always nodata.
  std::optional<double> nodata;
};

// Reads band options.band of the raster at path. Throws a usage columba::Error naming the file
// and, where GDAL gives one, its reason, when the file is missing or unreadable, is not a raster,
// has no such band, holds colour (palette, RGB, alpha, ...) or complex values rather than heights,
// or has a rotated geotransform.
ElevationGrid read_elevation_grid(const std::filesystem::path& path,
                                  const RasterOptions& options = {});

}  // namespace columba::raster
