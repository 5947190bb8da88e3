#include "raster_terrain.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include "columba/error.hpp"
#include "json_reader.hpp"

namespace columba::uav {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

}  // namespace

RasterTerrain::RasterTerrain(raster::ElevationGrid grid, double wall)
    : grid_(std::move(grid)), extent_(grid_.extent()), wall_(wall) {
  Level patches{grid_.rows() - 1, grid_.columns() - 1, {}};
  patches.maxima.reserve(patches.rows * patches.columns);
  for (std::size_t r = 0; r < patches.rows; ++r)
    for (std::size_t c = 0; c < patches.columns; ++c) {
      const double highest = std::max(
          {grid_.cell(r, c), grid_.cell(r, c + 1), grid_.cell(r + 1, c), grid_.cell(r + 1, c + 1)});
      const bool nodata = grid_.is_nodata(r, c) || grid_.is_nodata(r, c + 1) ||
                          grid_.is_nodata(r + 1, c) || grid_.is_nodata(r + 1, c + 1);
      patches.maxima.push_back(nodata ? kInfinity : highest);
    }
  pyramid_.push_back(std::move(patches));
  while (pyramid_.back().rows > 1 || pyramid_.back().columns > 1) {
    const Level& below = pyramid_.back();
    Level up{(below.rows + 1) / 2, (below.columns + 1) / 2, {}};
    up.maxima.assign(up.rows * up.columns, -kInfinity);
    for (std::size_t r = 0; r < below.rows; ++r)
      for (std::size_t c = 0; c < below.columns; ++c) {
        double& block = up.maxima[(r / 2) * up.columns + c / 2];
        block = std::max(block, below.maxima[r * below.columns + c]);
      }
    pyramid_.push_back(std::move(up));
  }
}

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

double RasterTerrain::bound_over(double x0, double x1, double y0, double y1) const {
  const auto [ua, va] = grid_.grid_point(x0, y0);
  const auto [ub, vb] = grid_.grid_point(x1, y1);
  return bound_on_patches(std::min(ua, ub), std::max(ua, ub), std::min(va, vb), std::max(va, vb));
}

double RasterTerrain::bound_on_patches(double u_lo, double u_hi, double v_lo, double v_hi) const {
  const Level& base = pyramid_.front();
  if (u_lo < 0 || v_lo < 0 || u_hi > static_cast<double>(base.columns) ||
      v_hi > static_cast<double>(base.rows))
    return kInfinity;
  // The patches the rectangle touches (patch c spans grid coordinates [c, c + 1]).
  const auto patch = [](double w, std::size_t count) {
    return std::min(static_cast<std::size_t>(w), count - 1);
  };
  std::size_t c0 = patch(u_lo, base.columns), c1 = patch(u_hi, base.columns);
  std::size_t r0 = patch(v_lo, base.rows), r1 = patch(v_hi, base.rows);
  std::size_t level = 0;
  while (c1 - c0 > 1 || r1 - r0 > 1) c0 /= 2, c1 /= 2, r0 /= 2, r1 /= 2, ++level;
  const Level& l = pyramid_[level];
  return std::max({l.maxima[r0 * l.columns + c0], l.maxima[r0 * l.columns + c1],
                   l.maxima[r1 * l.columns + c0], l.maxima[r1 * l.columns + c1]});
}

namespace {

// What a point of the segment lies on: a line of constant x (a column of cell centres), of
// constant y (a row), or neither.
enum class Line { none, column, row };

// A piece [t0, t1] of the segment, its ends on lines or at the segment's ends.
struct Piece {
  double t0, t1;
};

// The branch and bound's pieces still to visit, depth first: each split halves the lines of one
// axis of a piece, so the stack holds at most log2 of each axis' lines plus one (41 pieces for a
// million cells a side).
constexpr std::size_t kMaxPieces = 64;

// The integers strictly between lo and hi that lie in [0, last], as [first, final]. A piece's end
// on a line comes back from its t with rounding: kOnLine keeps that line off the inside.
constexpr double kOnLine = 1e-9;
struct Lines {
  double first, final;
  double count() const { return final - first + 1; }
};
Lines lines_within(double lo, double hi, double last) {
  return {std::max(std::floor(lo + kOnLine) + 1, 0.0), std::min(std::ceil(hi - kOnLine) - 1, last)};
}

}  // namespace

Terrain::SegmentPeak RasterTerrain::highest_point(const double* a, const double* b,
                                                  double floor) const {
  // In grid coordinates (cell centres on the integers) the segment is (u0, v0) + t·(du, dv).
  const raster::ElevationGrid::GridPoint from = grid_.grid_point(a[0], a[1]);
  const raster::ElevationGrid::GridPoint to = grid_.grid_point(b[0], b[1]);
  const double u0 = from.column, v0 = from.row, du = to.column - u0, dv = to.row - v0;
  const double dz = b[2] - a[2];
  const auto last_column = static_cast<double>(grid_.columns() - 1);
  const auto last_row = static_cast<double>(grid_.rows() - 1);
  const auto rise_at = [&](double t) {
    return height(a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])) - (a[2] + t * dz);
  };
  // The rise at t on a line of centres (column or row `index`): linear between two cells there.
  // With nodata anywhere, the point rule (which asks a whole patch) decides instead.
  const auto on_line = [&](Line line, double index, double t) {
    if (!grid_.complete()) return rise_at(t);
    const double w = line == Line::column ? v0 + t * dv : u0 + t * du;
    const double last = line == Line::column ? last_row : last_column;
    if (!(w >= 0 && w <= last)) return rise_at(t);
    const double k = std::min(std::floor(w), last - 1), f = w - k;
    const auto i = static_cast<std::size_t>(index), j = static_cast<std::size_t>(k);
    const double h0 = line == Line::column ? grid_.cell(j, i) : grid_.cell(i, j);
    const double h1 = line == Line::column ? grid_.cell(j + 1, i) : grid_.cell(i, j + 1);
    const double h = h0 + f * (h1 - h0);
    return std::isnan(h) ? rise_at(t) : h - (a[2] + t * dz);
  };
  SegmentPeak peak;
  double best = rise_at(0.0);
  const auto consider = [&](double t, double rise, Line line) {
    if (rise <= best) return;
    best = rise;
    peak = {t, line == Line::column ? 1.0 : 0.0, line == Line::row ? 1.0 : 0.0};
  };
  consider(1.0, rise_at(1.0), Line::none);
  // Within one patch the height is bilinear, so the rise along the segment is a quadratic in t:
  // highest at an end of the piece (considered when the piece was made) or at its vertex. Off
  // the raster and over nodata (the wall) the piece's middle stands for it: the wall's edges are
  // steps, on which the point rule may fall either side, and any point of the wall is far above
  // every altitude a path has (raster_terrain.hpp).
  const auto solve_patch = [&](const Piece& piece) {
    const double tm = (piece.t0 + piece.t1) / 2, um = u0 + tm * du, vm = v0 + tm * dv;
    if (!(um >= 0 && um <= last_column && vm >= 0 && vm <= last_row)) {
      consider(tm, rise_at(tm), Line::none);
      return;
    }
    const double c = std::min(std::floor(um), last_column - 1);
    const double r = std::min(std::floor(vm), last_row - 1);
    const auto ci = static_cast<std::size_t>(c), ri = static_cast<std::size_t>(r);
    const double h00 = grid_.cell(ri, ci), h01 = grid_.cell(ri, ci + 1);
    const double h10 = grid_.cell(ri + 1, ci), h11 = grid_.cell(ri + 1, ci + 1);
    if (std::isnan(h00 + h01 + h10 + h11)) {
      consider(tm, rise_at(tm), Line::none);
      return;
    }
    // h = h00 + A·p + B·q + C·p·q with p = (u0 − c) + t·du, q = (v0 − r) + t·dv.
    const double A = h01 - h00, B = h10 - h00, C = h11 - h10 - h01 + h00;
    const double p = u0 - c, q = v0 - r;
    const double k0 = h00 + A * p + B * q + C * p * q - a[2];
    const double k1 = A * du + B * dv + C * (p * dv + q * du) - dz, k2 = C * du * dv;
    if (!(k2 < 0)) return;
    const double vertex = -k1 / (2 * k2);
    if (vertex > piece.t0 && vertex < piece.t1)
      consider(vertex, k0 + vertex * (k1 + vertex * k2), Line::none);
  };
  // Branch and bound over pieces of the segment split at lines of cell centres: a piece whose
  // pyramid bound minus its lowest altitude cannot beat the best rise so far is dropped; a piece
  // within one patch is solved exactly.
  std::array<Piece, kMaxPieces> pieces;
  std::size_t open = 0;
  pieces[open++] = {0.0, 1.0};
  while (open > 0) {
    const Piece piece = pieces[--open];
    const double ua = u0 + piece.t0 * du, ub = u0 + piece.t1 * du;
    const double va = v0 + piece.t0 * dv, vb = v0 + piece.t1 * dv;
    const Lines across_u = lines_within(std::min(ua, ub), std::max(ua, ub), last_column);
    const Lines across_v = lines_within(std::min(va, vb), std::max(va, vb), last_row);
    if (across_u.count() <= 0 && across_v.count() <= 0) {
      solve_patch(piece);
      continue;
    }
    const double lowest = a[2] + std::min(piece.t0 * dz, piece.t1 * dz);
    const double bound =
        bound_on_patches(std::min(ua, ub), std::max(ua, ub), std::min(va, vb), std::max(va, vb));
    if (bound - lowest <= std::max(best, floor)) continue;
    // Split at the middle line of the axis with more of them.
    const bool on_u = across_u.count() >= across_v.count();
    const Lines& lines = on_u ? across_u : across_v;
    const double middle = std::floor((lines.first + lines.final) / 2);
    const double t = on_u ? (middle - u0) / du : (middle - v0) / dv;
    const Line line = on_u ? Line::column : Line::row;
    // A line at the very end of the piece (rounding), or no room left to split: the piece is
    // taken as the patch at its middle.
    if (!(t > piece.t0 && t < piece.t1) || open + 2 > kMaxPieces) {
      solve_patch(piece);
      continue;
    }
    consider(t, on_line(line, middle, t), line);
    pieces[open++] = {piece.t0, t};
    pieces[open++] = {t, piece.t1};
  }
  return peak;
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
