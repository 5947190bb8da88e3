#include "raster_terrain.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "columba/error.hpp"
#include "json_reader.hpp"

namespace columba::uav {

RasterTerrain::RasterTerrain(raster::ElevationGrid grid, double wall)
    : grid_(std::move(grid)), extent_(grid_.extent()), wall_(wall) {}

bool RasterTerrain::defined_at(double x, double y) const { return grid_.height(x, y).has_value(); }

void RasterTerrain::heights(std::size_t n, const double* x, const double* y, double* z,
                            double* dzdx, double* dzdy) const {
  for (std::size_t i = 0; i < n; ++i) {
    double height = 0, slope_x = 0, slope_y = 0;
    if (const auto sample = grid_.sample(x[i], y[i])) {
      height = sample->height;
      slope_x = sample->dh_dx;
      slope_y = sample->dh_dy;
    } else {
      // Outside by (ox, oy) along each axis (0 inside the rectangle, as over a nodata hole).
      const double ox = x[i] < extent_.x_min   ? x[i] - extent_.x_min
                        : x[i] > extent_.x_max ? x[i] - extent_.x_max
                                               : 0.0;
      const double oy = y[i] < extent_.y_min   ? y[i] - extent_.y_min
                        : y[i] > extent_.y_max ? y[i] - extent_.y_max
                                               : 0.0;
      const double distance = std::hypot(ox, oy);
      height = wall_ + distance;
      slope_x = distance > 0 ? ox / distance : 0.0;
      slope_y = distance > 0 ? oy / distance : 0.0;
    }
    z[i] = height;
    if (dzdx != nullptr) {
      dzdx[i] = slope_x;
      dzdy[i] = slope_y;
    }
  }
}

namespace {

// Heights are bounded as the scenario's own lengths are, so that the cost stays finite: a raster
// of doubles may hold 1e300, and a file's own scale multiplies in too.
void check_heights(const raster::ElevationGrid& grid, const RasterTerrainSpec& spec,
                   const std::string& source) {
  for (std::size_t row = 0; row < grid.rows(); ++row) {
    for (std::size_t column = 0; column < grid.columns(); ++column) {
      const double height = grid.cell(row, column);
      if (std::isnan(height) || std::abs(height) <= kMaxScenarioLength) continue;
      throw usage_error("scenario '" + source + "': key 'terrain.raster': " + spec.file.string() +
                        ": the height of cell (row " + std::to_string(row) + ", column " +
                        std::to_string(column) + ") is " + format_number(height) +
                        " km (the file's value · scale + offset), beyond ±" +
                        format_number(kMaxScenarioLength) + " km");
    }
  }
}

}  // namespace

raster::ElevationGrid read_raster_terrain(const RasterTerrainSpec& spec,
                                          const std::string& source) {
  raster::RasterOptions options;
  options.scale = spec.scale;
  options.offset = spec.offset;
  options.origin = spec.origin;
  options.cell_size = spec.cell_size;
  std::optional<raster::ElevationGrid> grid;
  try {
    grid.emplace(raster::read_elevation_grid(spec.file, options));
  } catch (const Error& e) {
    throw usage_error("scenario '" + source + "': key 'terrain.raster': " + e.what());
  }
  check_heights(*grid, spec, source);
  return std::move(*grid);
}

}  // namespace columba::uav
