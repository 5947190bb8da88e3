#include "scenario.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "columba/error.hpp"
#include "json_reader.hpp"
#include "scenario_parts.hpp"

namespace columba::uav {

namespace {

// Largest accepted waypoint count: beyond it the scratch buffers of one evaluation stop fitting
// in cache and no solver of this project can search the 3·W dimensions anyway.
constexpr long long kMaxWaypoints = 100000;
constexpr double kWeightSumTolerance = 1e-9;

// Bounds that keep the cost finite (docs/spec.md §2.3) for every accepted scenario. With every
// length and coordinate within kMaxScenarioLength (km; 25 times round the Earth), a segment is
// shorter than 4e6, so with W <= 1e5 (W + 1 segments, 6W + 7 check points): J_l = sum l^2 < 2e18;
// J_t = sum_i (l_i/5) sum_k t_k sum_s 1/d^4, with d floored at 1e-6 and t_k <= kMaxLevel, is below
// 4e41 per threat; a check point's violation is below 1e7 per term (analytic terrain, clearance,
// altitude, one threat's radius), so penalty <= kMaxPenalty keeps mu * violation below 1e28 per
// threat. All stay far below 1.8e308 even with millions of threats. The terrain's alpha and beta
// are bounded alike, so that cos(alpha r) and sin(beta r) get finite arguments.
constexpr double kMaxLevel = 1e6;
constexpr double kMaxPenalty = 1e15;
constexpr double kMaxCost = 1e300;
// The altitude (m above mean sea level) of the local frame's z = 0 on the Earth: from the deepest
// ocean trench to the top of the stratosphere, so every mission altitude written from it is a real
// one.
constexpr double kMinOriginAltitude = -11000;
constexpr double kMaxOriginAltitude = 50000;

using nlohmann::json;

}  // namespace

Point3 read_point(const JsonReader& reader, const json& object, const std::string& parent,
                  const char* name) {
  const std::string key = JsonReader::child(parent, name);
  const json& value = reader.array(object, parent, name);
  if (value.size() != 3) {
    reader.fail(key, "must be an array of 3 numbers [x, y, z] (got " +
                         std::to_string(value.size()) + " entries)");
  }
  double xyz[3];
  for (std::size_t i = 0; i < 3; ++i) {
    const std::string element = JsonReader::element(key, i);
    if (!value[i].is_number()) reader.fail(element, "must be a number");
    xyz[i] = value[i].get<double>();
    if (!std::isfinite(xyz[i])) reader.fail(element, "must be finite");
    reader.require_magnitude(xyz[i], element, kMaxScenarioLength);
  }
  return {xyz[0], xyz[1], xyz[2]};
}

namespace {

std::array<double, 2> read_pair(const JsonReader& reader, const json& object, const char* name) {
  const std::string key = JsonReader::child("terrain", name);
  const json& value = reader.array(object, "terrain", name);
  if (value.size() != 2 || !value[0].is_number() || !value[1].is_number()) {
    reader.fail(key, "must be an array of 2 numbers");
  }
  const std::array<double, 2> pair{value[0].get<double>(), value[1].get<double>()};
  if (!std::isfinite(pair[0]) || !std::isfinite(pair[1])) reader.fail(key, "must be finite");
  reader.require_magnitude(pair[0], key + "[0]", kMaxScenarioLength);
  reader.require_magnitude(pair[1], key + "[1]", kMaxScenarioLength);
  return pair;
}

RasterTerrainSpec read_raster(const JsonReader& reader, const json& terrain,
                              const std::filesystem::path& base_dir) {
  reader.expect_object(terrain, "terrain", {"raster"}, {"scale", "offset", "origin", "cell_size"});
  RasterTerrainSpec spec;
  const std::filesystem::path file = reader.text(terrain, "terrain", "raster");
  if (file.empty()) reader.fail("terrain.raster", "must name a raster file");
  spec.file = file.is_absolute() ? file : base_dir / file;
  if (terrain.contains("scale")) spec.scale = reader.number(terrain, "terrain", "scale");
  if (terrain.contains("offset")) spec.offset = reader.number(terrain, "terrain", "offset");
  reader.require_magnitude(spec.scale, "terrain.scale", kMaxScenarioLength);
  reader.require_magnitude(spec.offset, "terrain.offset", kMaxScenarioLength);
  if (spec.scale == 0) reader.fail("terrain.scale", "must not be 0");
  if (terrain.contains("origin")) spec.origin = read_pair(reader, terrain, "origin");
  if (terrain.contains("cell_size")) {
    spec.cell_size = read_pair(reader, terrain, "cell_size");
    if ((*spec.cell_size)[0] == 0 || (*spec.cell_size)[1] == 0) {
      reader.fail("terrain.cell_size", "must not be 0 in either direction");
    }
  }
  return spec;
}

TerrainSpec read_terrain(const JsonReader& reader, const json& root,
                         const std::filesystem::path& base_dir) {
  const json& terrain = root.at("terrain");
  if (terrain.is_object() && terrain.contains("raster"))
    return read_raster(reader, terrain, base_dir);
  reader.expect_object(terrain, "terrain", {"alpha", "beta", "amplitude"});
  AnalyticTerrainSpec spec;
  spec.alpha = reader.number(terrain, "terrain", "alpha");
  spec.beta = reader.number(terrain, "terrain", "beta");
  spec.amplitude = reader.number(terrain, "terrain", "amplitude");
  reader.require_non_negative(spec.amplitude, "terrain.amplitude");
  reader.require_magnitude(spec.alpha, "terrain.alpha", kMaxScenarioLength);
  reader.require_magnitude(spec.beta, "terrain.beta", kMaxScenarioLength);
  reader.require_magnitude(spec.amplitude, "terrain.amplitude", kMaxScenarioLength);
  return spec;
}

std::vector<Threat> read_threats(const JsonReader& reader, const json& root) {
  const json& list = reader.array(root, "", "threats");
  std::vector<Threat> threats;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string key = JsonReader::element("threats", i);
    reader.expect_object(list[i], key, {"x", "y", "radius", "level"});
    Threat t;
    t.x = reader.number(list[i], key, "x");
    t.y = reader.number(list[i], key, "y");
    t.radius = reader.number(list[i], key, "radius");
    t.level = reader.number(list[i], key, "level");
    reader.require_positive(t.radius, JsonReader::child(key, "radius"));
    reader.require_non_negative(t.level, JsonReader::child(key, "level"));
    reader.require_magnitude(t.x, JsonReader::child(key, "x"), kMaxScenarioLength);
    reader.require_magnitude(t.y, JsonReader::child(key, "y"), kMaxScenarioLength);
    reader.require_magnitude(t.radius, JsonReader::child(key, "radius"), kMaxScenarioLength);
    reader.require_magnitude(t.level, JsonReader::child(key, "level"), kMaxLevel);
    threats.push_back(t);
  }
  return threats;
}

void read_weights(const JsonReader& reader, const json& root, Scenario& s) {
  const json& weights = root.at("weights");
  reader.expect_object(weights, "weights", {"length", "threat", "altitude"});
  s.weight_length = reader.number(weights, "weights", "length");
  s.weight_threat = reader.number(weights, "weights", "threat");
  s.weight_altitude = reader.number(weights, "weights", "altitude");
  reader.require_non_negative(s.weight_length, "weights.length");
  reader.require_non_negative(s.weight_threat, "weights.threat");
  reader.require_non_negative(s.weight_altitude, "weights.altitude");
  const double sum = s.weight_length + s.weight_threat + s.weight_altitude;
  if (std::abs(sum - 1.0) > kWeightSumTolerance) {
    reader.fail("weights", "length + threat + altitude must be 1 (got " + format_number(sum) + ")");
  }
}

void read_bounds(const JsonReader& reader, const json& root, Scenario& s) {
  const json& bounds = root.at("bounds");
  reader.expect_object(bounds, "bounds", {"half_width", "z_min", "z_max"});
  s.half_width = reader.number(bounds, "bounds", "half_width");
  s.z_min = reader.number(bounds, "bounds", "z_min");
  s.z_max = reader.number(bounds, "bounds", "z_max");
  reader.require_positive(s.half_width, "bounds.half_width");
  reader.require_magnitude(s.half_width, "bounds.half_width", kMaxScenarioLength);
  reader.require_magnitude(s.z_min, "bounds.z_min", kMaxScenarioLength);
  reader.require_magnitude(s.z_max, "bounds.z_max", kMaxScenarioLength);
  if (!(s.z_min < s.z_max)) {
    reader.fail("bounds", "z_min must be < z_max (got z_min = " + format_number(s.z_min) +
                              ", z_max = " + format_number(s.z_max) + ")");
  }
}

}  // namespace

int read_waypoints(const JsonReader& reader, const json& object, const std::string& parent) {
  const long long w = reader.integer(object, parent, "waypoints");
  if (w < 1 || w > kMaxWaypoints) {
    reader.fail(
        JsonReader::child(parent, "waypoints"),
        "must be in [1, " + std::to_string(kMaxWaypoints) + "] (got " + std::to_string(w) + ")");
  }
  return static_cast<int>(w);
}

namespace {

// "geo": {"origin": [latitude_deg, longitude_deg, altitude_m]} or {"crs": "raster"[,
// "altitude_m": A]}; docs/spec.md §2.6.
GeoSpec read_geo_origin(const JsonReader& reader, const json& geo) {
  const json& origin = reader.array(geo, "geo", "origin");
  if (origin.size() != 3)
    reader.fail("geo.origin", "must be [latitude_deg, longitude_deg, altitude_m] (got " +
                                  std::to_string(origin.size()) + " entries)");
  static constexpr const char* kNames[] = {"latitude_deg", "longitude_deg", "altitude_m"};
  static constexpr double kLowest[] = {-90, -180, kMinOriginAltitude};
  static constexpr double kHighest[] = {90, 180, kMaxOriginAltitude};
  double values[3];
  for (std::size_t i = 0; i < 3; ++i) {
    const std::string key = JsonReader::element("geo.origin", i);
    if (!origin[i].is_number()) reader.fail(key, std::string(kNames[i]) + " must be a number");
    values[i] = origin[i].get<double>();
    reader.require_range(values[i], key, kNames[i], kLowest[i], kHighest[i]);
  }
  return {false, values[0], values[1], values[2]};
}

GeoSpec read_geo_raster(const JsonReader& reader, const json& geo, const Scenario& s) {
  if (reader.text(geo, "geo", "crs") != "raster")
    reader.fail("geo.crs",
                "the only CRS a scenario may name is \"raster\" (the terrain "
                "raster's own); otherwise give geo.origin");
  if (!std::holds_alternative<RasterTerrainSpec>(s.terrain))
    reader.fail("geo.crs", "\"raster\" needs a raster terrain (terrain.raster)");
  GeoSpec spec;
  spec.raster_crs = true;
  if (geo.contains("altitude_m")) {
    spec.altitude_m = reader.number(geo, "geo", "altitude_m");
    reader.require_range(spec.altitude_m, "geo.altitude_m", "altitude_m", kMinOriginAltitude,
                         kMaxOriginAltitude);
  }
  return spec;
}

GeoSpec read_geo(const JsonReader& reader, const json& root, const Scenario& s) {
  const json& geo = root.at("geo");
  reader.expect_object(geo, "geo", {}, {"origin", "crs", "altitude_m"});
  if (geo.contains("origin") == geo.contains("crs"))
    reader.fail("geo",
                "give exactly one of origin [latitude_deg, longitude_deg, altitude_m] "
                "and crs \"raster\"");
  if (geo.contains("crs")) return read_geo_raster(reader, geo, s);
  if (geo.contains("altitude_m"))
    reader.fail("geo.altitude_m", "with geo.origin the altitude is origin[2]");
  return read_geo_origin(reader, geo);
}

void read_optional(const JsonReader& reader, const json& root, Scenario& s) {
  if (root.contains("description")) s.description = reader.text(root, "", "description");
  if (root.contains("penalty")) {
    s.penalty = reader.number(root, "", "penalty");
    reader.require_non_negative(s.penalty, "penalty");
    reader.require_magnitude(s.penalty, "penalty", kMaxPenalty);
  }
  if (root.contains("best_known_cost")) {
    // Reported as the ratio J / J_best, which reads as one only against a positive cost.
    s.best_known_cost = reader.number(root, "", "best_known_cost");
    reader.require_positive(*s.best_known_cost, "best_known_cost");
    reader.require_magnitude(*s.best_known_cost, "best_known_cost", kMaxCost);
  }
  if (root.contains("geo")) s.geo = read_geo(reader, root, s);
  s.whole_segments = std::holds_alternative<RasterTerrainSpec>(s.terrain);
  if (root.contains("whole_segments")) {
    const json& value = root.at("whole_segments");
    if (!value.is_boolean()) reader.fail("whole_segments", "must be true or false");
    s.whole_segments = value.get<bool>();
  }
}

}  // namespace

void check_endpoints_apart(const JsonReader& reader, const Point3& start, const Point3& goal,
                           const std::string& goal_key) {
  if (start.x == goal.x && start.y == goal.y) {
    reader.fail(goal_key,
                "must differ from start in x or y (the along-track axis points from "
                "start to goal)");
  }
}

void read_world(const JsonReader& reader, const json& root, const std::filesystem::path& base_dir,
                Scenario& s) {
  s.name = reader.text(root, "", "name");
  s.terrain = read_terrain(reader, root, base_dir);
  s.threats = read_threats(reader, root);
  read_weights(reader, root, s);
  read_bounds(reader, root, s);
  s.clearance = reader.number(root, "", "clearance");
  reader.require_non_negative(s.clearance, "clearance");
  reader.require_magnitude(s.clearance, "clearance", kMaxScenarioLength);
  read_optional(reader, root, s);
}

Scenario parse_scenario(std::string_view text, const std::string& source,
                        const std::filesystem::path& base_dir) {
  const JsonReader reader("scenario", source);
  const json root = reader.parse(text);
  reader.expect_object(root, "",
                       {"name", "start", "goal", "terrain", "threats", "weights", "waypoints",
                        "bounds", "clearance"},
                       {"description", "penalty", "best_known_cost", "geo", "whole_segments"});
  Scenario s;
  s.source = source;
  s.start = read_point(reader, root, "", "start");
  s.goal = read_point(reader, root, "", "goal");
  s.waypoints = read_waypoints(reader, root, "");
  read_world(reader, root, base_dir, s);
  check_endpoints_apart(reader, s.start, s.goal, "goal");
  return s;
}

std::string read_text_file(const std::filesystem::path& file, const char* what) {
  std::error_code ignored;
  const std::string name = std::string(what) + " '" + file.string() + "'";
  if (std::filesystem::is_directory(file, ignored))
    throw usage_error(name + ": is a directory, not a file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw usage_error(name + ": cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw usage_error(name + ": cannot read the file");
  return text.str();
}

Scenario load_scenario_file(const std::filesystem::path& file) {
  return parse_scenario(read_text_file(file, "scenario"), file.string(), file.parent_path());
}

}  // namespace columba::uav
