#include "columba/raster/elevation_grid.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>
#include <utility>

#include "columba/error.hpp"

namespace columba::raster {
namespace {

bool finite_transform(const GeoTransform& g) {
  return std::isfinite(g.origin_x) && std::isfinite(g.origin_y) && std::isfinite(g.cell_width) &&
         std::isfinite(g.cell_height);
}

void check_shape(std::size_t rows, std::size_t columns, std::size_t values,
                 const GeoTransform& transform) {
  if (rows < 2 || columns < 2) {
    throw Error("elevation grid: needs at least 2 x 2 cells for bilinear heights, got " +
                std::to_string(rows) + " x " + std::to_string(columns));
  }
  if (values != rows * columns) {
    throw Error("elevation grid: " + std::to_string(rows) + " x " + std::to_string(columns) +
                " cells need " + std::to_string(rows * columns) + " heights, got " +
                std::to_string(values));
  }
  if (!finite_transform(transform) || transform.cell_width == 0.0 || transform.cell_height == 0.0) {
    throw Error("elevation grid: the origin must be finite and the cell size finite and non-zero");
  }
}

// Clamps the integer part of a grid coordinate in [0, last] to a patch index in [0, last - 1].
std::size_t patch_index(double coordinate, std::size_t last) {
  const auto index = static_cast<std::size_t>(std::floor(coordinate));
  return index < last ? index : last - 1;
}

}  // namespace

ElevationGrid::ElevationGrid(std::size_t rows, std::size_t columns, std::vector<double> heights,
                             GeoTransform transform)
    : rows_(rows), columns_(columns), heights_(std::move(heights)), transform_(transform) {
  check_shape(rows_, columns_, heights_.size(), transform_);
  complete_ = true;
  for (double h : heights_) complete_ = complete_ && !std::isnan(h);
}

std::optional<ElevationGrid::Patch> ElevationGrid::locate(double x, double y) const {
  const GridPoint g = grid_point(x, y);
  const double u = g.column, v = g.row;
  const auto last_column = static_cast<double>(columns_ - 1);
  const auto last_row = static_cast<double>(rows_ - 1);
  if (!(u >= 0.0 && u <= last_column && v >= 0.0 && v <= last_row)) return std::nullopt;
  Patch p;
  p.column = patch_index(u, columns_ - 1);
  p.row = patch_index(v, rows_ - 1);
  p.t = u - static_cast<double>(p.column);
  p.s = v - static_cast<double>(p.row);
  return p;
}

Extent ElevationGrid::extent() const {
  const double x0 = transform_.centre_x(0.0);
  const double x1 = transform_.centre_x(static_cast<double>(columns_ - 1));
  const double y0 = transform_.centre_y(0.0);
  const double y1 = transform_.centre_y(static_cast<double>(rows_ - 1));
  return Extent{std::min(x0, x1), std::max(x0, x1), std::min(y0, y1), std::max(y0, y1)};
}

bool ElevationGrid::contains(double x, double y) const { return locate(x, y).has_value(); }

std::optional<double> ElevationGrid::height(double x, double y) const {
  const auto s = sample(x, y);
  if (!s) return std::nullopt;
  return s->height;
}

std::optional<Sample> ElevationGrid::sample(double x, double y) const {
  const auto p = locate(x, y);
  if (!p) return std::nullopt;
  const double h00 = cell(p->row, p->column);
  const double h01 = cell(p->row, p->column + 1);
  const double h10 = cell(p->row + 1, p->column);
  const double h11 = cell(p->row + 1, p->column + 1);
  // NaN (nodata) in any corner propagates to the sum, so one test covers all four.
  const double near_row = h00 + p->t * (h01 - h00);
  const double far_row = h10 + p->t * (h11 - h10);
  Sample out;
  out.height = near_row + p->s * (far_row - near_row);
  if (std::isnan(out.height)) return std::nullopt;
  const double dh_dt = (1.0 - p->s) * (h01 - h00) + p->s * (h11 - h10);
  const double dh_ds = far_row - near_row;
  out.dh_dx = dh_dt / transform_.cell_width;
  out.dh_dy = dh_ds / transform_.cell_height;
  return out;
}

}  // namespace columba::raster
