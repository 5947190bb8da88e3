#pragma once
// The benchmark's terrain H and how it turns a node's height above ground into an absolute
// altitude, with MATLAB's indexing and arithmetic (see README.md, "Quirks").

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace columba::spso {

// How z + H(round(y), round(x)) is computed.
enum class HeightArithmetic {
  // The benchmark in MATLAB (and Octave given the same float32 grid): H is single, so z is
  // rounded to single and the sum is a single-precision addition, stored back as a double.
  single,
  // The same sum in double precision, as a port that holds the grid in doubles computes it.
  exact,
  // What unmodified GNU Octave computes: its imread turns the float32 TIFF into a uint16 image
  // of 65535 in every cell, and uint16 arithmetic saturates, so z + H is 65535 for every z >= 0.
  octave_imread,
};

HeightArithmetic parse_height_arithmetic(const std::string& name);

class Terrain {
 public:
  // Reads the raster at path through columba_raster, sets negative cells to 0 as the benchmark's
  // CreateModel.m does, and keeps the float32 values. Nodata cells are refused.
  Terrain(const std::filesystem::path& path, HeightArithmetic arithmetic);

  std::size_t rows() const { return rows_; }        // MATLAB's size(H, 1): the y range
  std::size_t columns() const { return columns_; }  // size(H, 2): the x range
  const std::filesystem::path& file() const { return file_; }

  // True when H(round(y), round(x)) exists: both rounded indices within 1..size. MATLAB would
  // raise an index error elsewhere.
  bool indexable(double x, double y) const;
  // z + H(round(y), round(x)), with the arithmetic chosen at construction. Requires indexable().
  double absolute_altitude(double x, double y, double z) const;
  // H(row, column), 1-based as in MATLAB.
  float height(std::size_t row, std::size_t column) const;

 private:
  std::filesystem::path file_;
  HeightArithmetic arithmetic_;
  std::size_t rows_ = 0;
  std::size_t columns_ = 0;
  std::vector<float> heights_;  // row-major
};

// The bundled ChrismasTerrain.tif, found from the plugin's own location: the plugin lives in
// <prefix>/lib/columba/plugins and the data in <prefix>/share/columba/spso, in the build tree and
// in an install alike.
std::filesystem::path bundled_terrain();

}  // namespace columba::spso
