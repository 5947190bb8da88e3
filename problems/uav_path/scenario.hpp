#pragma once
// A UAV scenario: start, goal, terrain, threats, weights, bounds (docs/spec.md §2), read from a
// JSON file and validated key by key. The format is documented in problems/uav_path/README.md.

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace columba::uav {

// The largest magnitude of every length, coordinate and height a scenario gives, in km (25 times
// round the Earth), a raster terrain's heights included: with the other bounds of scenario.cpp it
// keeps the cost of every accepted scenario finite (the derivation is there).
inline constexpr double kMaxScenarioLength = 1e6;

struct Point3 {
  double x = 0, y = 0, z = 0;
};

// A vertical no-fly cylinder of infinite height; level t_k scales its threat cost.
struct Threat {
  double x = 0, y = 0, radius = 1, level = 0;
};

// The paper's sinusoidal terrain, docs/spec.md §2.1: z = A·|sin(x/5 + 1) + sin(y/5) + cos(α·r) +
// sin(β·r)|.
struct AnalyticTerrainSpec {
  double alpha = 0, beta = 0, amplitude = 1;
};

// An elevation raster read through GDAL (framework/raster, columba_raster): heights are the file's
// values · scale + offset, placed by the file's geotransform unless origin (the outer corner of
// cell (0, 0)) or cell_size ((width, height) of a cell; negative height: row 0 is north) is given.
struct RasterTerrainSpec {
  std::filesystem::path file;  // resolved against the scenario file's folder
  double scale = 1, offset = 0;
  std::optional<std::array<double, 2>> origin;
  std::optional<std::array<double, 2>> cell_size;
};

using TerrainSpec = std::variant<AnalyticTerrainSpec, RasterTerrainSpec>;

// Where the local frame lies on the Earth (the optional key "geo"). Heights: local z (km) is
// height above altitude_m, so altitude above mean sea level = altitude_m + 1000·z.
struct GeoSpec {
  // false ("geo": {"origin": [latitude, longitude, altitude_m]}): local x, y are east and north
  // in km of the azimuthal equidistant projection of WGS 84 centred on (latitude, longitude).
  // true ("geo": {"crs": "raster"}): local x, y map to the terrain raster's own CRS through its
  // cells — the point of a cell under terrain.origin / cell_size is the CRS point of the same
  // cell under the file's geotransform.
  bool raster_crs = false;
  double latitude_deg = 0, longitude_deg = 0;
  double altitude_m = 0;
};

struct Scenario {
  std::string source;  // where it came from, for messages: a path or "bundled map 'map1'"
  std::string name;
  std::string description;
  Point3 start, goal;
  TerrainSpec terrain;
  std::vector<Threat> threats;
  double weight_length = 0, weight_threat = 0, weight_altitude = 0;  // c1, c2, c3
  int waypoints = 1;
  double half_width = 1, z_min = 0, z_max = 1;
  double clearance = 0;
  double penalty = 1e4;  // μ
  // Also check each segment where it comes closest to the terrain and to each threat's axis, not
  // only at its samples (docs/spec.md §2.3). Key whole_segments; by default on over a raster,
  // whose ridges can be narrower than the samples' spacing, off over the paper's terrain.
  bool whole_segments = false;
  std::optional<double> best_known_cost;
  std::optional<GeoSpec> geo;
};

// Parses and validates a scenario; every error is a usage error naming `source` and the key.
// A relative raster path is resolved against base_dir. Checks that need the terrain (start or
// goal below it) are made by build_model().
Scenario parse_scenario(std::string_view text, const std::string& source,
                        const std::filesystem::path& base_dir = {});
// Reads a file; an unreadable file is a usage error naming it.
Scenario load_scenario_file(const std::filesystem::path& file);

// The whole text of a file; a directory, or a file that cannot be opened or read, is a usage
// error naming `what` ("scenario") and the file.
std::string read_text_file(const std::filesystem::path& file, const char* what);

}  // namespace columba::uav
