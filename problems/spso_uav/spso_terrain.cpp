#include "spso_terrain.hpp"

#include <algorithm>
#include <boost/dll/runtime_symbol_info.hpp>
#include <cmath>

#include "columba/error.hpp"
#include "columba/raster/elevation_grid.hpp"

namespace columba::spso {
namespace {

// Octave's imread of the float32 TIFF (GraphicsMagick, 16-bit quantum) saturates every sample.
constexpr double kOctaveImreadCell = 65535.0;

// Octave's double + uint16: the double sum rounded half away from zero, saturated to 0..65535,
// NaN becoming 0.
double saturated_uint16(double value) {
  if (std::isnan(value)) return 0.0;
  return std::clamp(std::round(value), 0.0, 65535.0);
}

}  // namespace

HeightArithmetic parse_height_arithmetic(const std::string& name) {
  if (name == "single") return HeightArithmetic::single;
  if (name == "double") return HeightArithmetic::exact;
  if (name == "octave_imread") return HeightArithmetic::octave_imread;
  throw usage_error("problem 'spso_uav': unknown heights '" + name +
                    "'; valid: single, double, octave_imread");
}

Terrain::Terrain(const std::filesystem::path& path, HeightArithmetic arithmetic)
    : file_(path), arithmetic_(arithmetic) {
  const raster::ElevationGrid grid = raster::read_elevation_grid(path);
  if (!grid.complete()) {
    throw usage_error("spso_uav terrain '" + path.string() +
                      "': has nodata cells; the benchmark needs a height in every cell");
  }
  rows_ = grid.rows();
  columns_ = grid.columns();
  heights_.reserve(rows_ * columns_);
  for (std::size_t r = 0; r < rows_; ++r) {
    for (std::size_t c = 0; c < columns_; ++c) {
      // The cells are float32 values held exactly in doubles; H(H < 0) = 0 as in CreateModel.m.
      const auto h = static_cast<float>(grid.cell(r, c));
      heights_.push_back(h < 0.0F ? 0.0F : h);
    }
  }
}

bool Terrain::indexable(double x, double y) const {
  const double column = std::round(x);
  const double row = std::round(y);
  return column >= 1.0 && column <= static_cast<double>(columns_) && row >= 1.0 &&
         row <= static_cast<double>(rows_);
}

float Terrain::height(std::size_t row, std::size_t column) const {
  return heights_[(row - 1) * columns_ + (column - 1)];
}

double Terrain::absolute_altitude(double x, double y, double z) const {
  const float h =
      height(static_cast<std::size_t>(std::round(y)), static_cast<std::size_t>(std::round(x)));
  switch (arithmetic_) {
    case HeightArithmetic::single:
      return static_cast<double>(static_cast<float>(z) + h);
    case HeightArithmetic::exact:
      return z + static_cast<double>(h);
    case HeightArithmetic::octave_imread:
      return saturated_uint16(z + kOctaveImreadCell);
  }
  return z;
}

std::filesystem::path bundled_terrain() {
  const std::filesystem::path plugin = boost::dll::this_line_location().string();
  return (plugin.parent_path() / COLUMBA_SPSO_DATA_FROM_PLUGIN / "ChrismasTerrain.tif")
      .lexically_normal();
}

}  // namespace columba::spso
