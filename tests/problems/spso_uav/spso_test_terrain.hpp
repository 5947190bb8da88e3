#pragma once
// Terrains written by the tests through GDAL, and the spso_uav problem built over them.

#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "columba/problem.hpp"
#include "columba/types.hpp"

namespace columba::spso::test {

// Writes a float32 GeoTIFF of rows x columns cells whose cell (row, column), 1-based as in MATLAB,
// holds height(row, column).
void write_terrain(const std::filesystem::path& path, int rows, int columns,
                   const std::function<float(int row, int column)>& height);

// The spso_uav problem from the bundled plugins with these options.
std::shared_ptr<Problem> make_spso(const nlohmann::json& options);

// A decision vector [x.., y.., z..] from its three blocks.
Vector nodes(std::initializer_list<double> x, std::initializer_list<double> y,
             std::initializer_list<double> z);

}  // namespace columba::spso::test
