#include "columba/mission/mission.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "columba/campaign/report_keys.hpp"
#include "columba/error.hpp"
#include "columba/json_reader.hpp"
#include "columba/mission/fleet.hpp"

namespace columba::mission {

namespace keys = campaign::report_keys;

namespace {

// Points on each no-fly circle's ring: a 1 km circle is then within 1.2 m of its polygon.
constexpr int kRingPoints = 72;

// A report's coordinates (local km) are bounded as a scenario's are (uav_path: 1e6 km), so that
// every altitude and position computed from them is finite.
constexpr double kMaxCoordinate = 1e6;
// The fastest speed (km/s) a report may give a vehicle, a fleet scenario's bound.
constexpr double kMaxSpeed = 1000;

Eigen::Vector3d point(const JsonReader& reader, const nlohmann::json& p, const std::string& key) {
  reader.array(p, key);
  if (p.size() != 3)
    reader.fail(key, "must be [x, y, z] (got " + std::to_string(p.size()) + " values)");
  Eigen::Vector3d v;
  for (std::size_t i = 0; i < 3; ++i) {
    const std::string k = JsonReader::element(key, i);
    v[static_cast<Eigen::Index>(i)] = reader.number(p[i], k);
    reader.require_range(v[static_cast<Eigen::Index>(i)], k, "a coordinate (km)", -kMaxCoordinate,
                         kMaxCoordinate);
  }
  return v;
}

std::vector<Eigen::Vector3d> path_of(const nlohmann::json& report, const std::string& where) {
  if (!report.is_object() || !report.contains(keys::start) || !report.contains(keys::goal) ||
      !report.contains(keys::waypoints))
    throw usage_error(where + ": the report has no path (\"start\", \"waypoints\", \"goal\")");
  const JsonReader reader(where);
  std::vector<Eigen::Vector3d> path{point(reader, report[keys::start], keys::start)};
  const auto& waypoints = reader.array(report[keys::waypoints], keys::waypoints);
  for (std::size_t j = 0; j < waypoints.size(); ++j)
    path.push_back(point(reader, waypoints[j], JsonReader::element(keys::waypoints, j)));
  path.push_back(point(reader, report[keys::goal], keys::goal));
  return path;
}

std::vector<double> ground_of(const nlohmann::json& report, std::size_t count,
                              const std::string& where) {
  if (!report.contains(keys::ground) || !report[keys::ground].is_array() ||
      report[keys::ground].size() != count)
    throw usage_error(where + ": the report has no \"ground\" (the terrain under each of the " +
                      std::to_string(count) + " path vertices), which mission altitudes need");
  const JsonReader reader(where);
  std::vector<double> ground;
  for (std::size_t j = 0; j < count; ++j) {
    const std::string key = JsonReader::element(keys::ground, j);
    ground.push_back(reader.number(report[keys::ground][j], key));
    reader.require_range(ground.back(), key, "a height (km)", -kMaxCoordinate, kMaxCoordinate);
  }
  return ground;
}

// A point of the report on the Earth; PROJ's refusal (a point too far round the Earth from the
// frame's origin) is the report's fault, named by its key.
Geodetic on_earth(const LocalFrame& frame, const Eigen::Vector3d& local, const std::string& where,
                  const std::string& key) {
  try {
    return frame.to_geodetic(local);
  } catch (const Error& e) {
    throw usage_error(where + ": key '" + key + "': " + e.what());
  }
}

NoFlyZone zone(const LocalFrame& frame, const nlohmann::json& threat, const std::string& where,
               const std::string& key) {
  const JsonReader reader(where);
  if (!threat.is_object() || !threat.contains("x") || !threat.contains("y") ||
      !threat.contains("radius"))
    reader.fail(key, "must be an object with \"x\", \"y\" and \"radius\" (km)");
  const double x = reader.number(threat, key, "x"), y = reader.number(threat, key, "y");
  const double r = reader.number(threat, key, "radius");
  for (const double v : {x, y, r})
    reader.require_range(v, key, "a threat's centre and radius (km)", -kMaxCoordinate,
                         kMaxCoordinate);
  const Geodetic centre = on_earth(frame, {x, y, 0}, where, key);
  NoFlyZone z{centre.latitude_deg, centre.longitude_deg, 1000.0 * r, {}};
  double twice_area = 0;  // of the ring in (longitude, latitude), positive when anticlockwise
  for (int k = 0; k <= kRingPoints; ++k) {
    const double a = 2 * std::numbers::pi * (k % kRingPoints) / kRingPoints;
    const Geodetic p = on_earth(frame, {x + r * std::cos(a), y + r * std::sin(a), 0}, where, key);
    if (!z.ring.empty())
      twice_area += z.ring.back()[1] * p.latitude_deg - p.longitude_deg * z.ring.back()[0];
    z.ring.push_back({p.latitude_deg, p.longitude_deg});
  }
  // Anticlockwise on the map, as RFC 7946 and KML want outer rings, even when the local frame
  // is mirrored (a raster whose rows run south).
  if (twice_area < 0) std::reverse(z.ring.begin(), z.ring.end());
  return z;
}

}  // namespace

double Mission::height(const Vertex& v, AltitudeReference reference) const {
  switch (reference) {
    case AltitudeReference::kAmsl:
      return v.position.amsl_m;
    case AltitudeReference::kHome:
      return v.position.amsl_m - home.amsl_m;
    case AltitudeReference::kTerrain:
      return v.position.amsl_m - v.ground_amsl_m;
  }
  return NAN;
}

LocalFrame frame_from_report(const nlohmann::json& report, const std::string& where) {
  if (!report.is_object() || !report.contains(keys::geo) || report[keys::geo].is_null())
    throw usage_error(where +
                      ": the problem is not placed on the Earth (its report has no \"geo\"); for "
                      "uav_path add to the scenario \"geo\": {\"origin\": [latitude_deg, "
                      "longitude_deg, altitude_m]} (problems/uav_path/README.md)");
  return LocalFrame(report[keys::geo], where);
}

Mission mission_from_report(const nlohmann::json& report, const std::string& where) {
  const LocalFrame frame = frame_from_report(report, where);
  const std::vector<Eigen::Vector3d> path = path_of(report, where);
  const std::vector<double> ground = ground_of(report, path.size(), where);
  Mission m;
  for (std::size_t j = 0; j < path.size(); ++j) {
    const std::string key = j == 0                 ? std::string(keys::start)
                            : j + 1 == path.size() ? std::string(keys::goal)
                                                   : JsonReader::element(keys::waypoints, j - 1);
    const Geodetic p = on_earth(frame, path[j], where, key);
    m.path.push_back({p, frame.altitude_m() + 1000.0 * ground[j]});
  }
  m.home = m.path.front().position;
  m.home.amsl_m = m.path.front().ground_amsl_m;
  const JsonReader reader(where);
  if (report.contains("name")) m.name = reader.text(report["name"], "name");
  if (report.contains("speed")) {
    const double speed = reader.number(report["speed"], "speed");
    if (!(speed > 0 && speed <= kMaxSpeed))
      reader.fail("speed",
                  "must be a speed in (0, 1000] km/s (got " + report["speed"].dump() + ")");
    m.speed_mps = 1000.0 * speed;
  }
  if (report.contains(keys::world) && report[keys::world].is_object() &&
      report[keys::world].contains("threats")) {
    const std::string key = std::string(keys::world) + ".threats";
    const auto& threats = JsonReader(where).array(report[keys::world]["threats"], key);
    for (std::size_t k = 0; k < threats.size(); ++k)
      m.threats.push_back(zone(frame, threats[k], where, JsonReader::element(key, k)));
  }
  return m;
}

std::vector<Mission> missions_from_fleet_report(const nlohmann::json& report,
                                                const std::string& where) {
  const JsonReader reader(where);
  if (!report.is_object() || !report.contains("vehicles"))
    reader.fail("vehicles", "missing (a fleet's report lists its vehicles)");
  const auto& vehicles = reader.array(report["vehicles"], "vehicles");
  if (vehicles.empty()) reader.fail("vehicles", "a fleet's report lists at least one vehicle");
  std::vector<Mission> missions;
  for (std::size_t k = 0; k < vehicles.size(); ++k) {
    const std::string key = JsonReader::element("vehicles", k);
    if (!vehicles[k].is_object() || !vehicles[k].contains("name"))
      reader.fail(key, "a vehicle of a fleet's report is an object with a \"name\"");
    missions.push_back(mission_from_report(
        vehicle_report(report, vehicles[k]),
        where + ", vehicle '" + reader.text(vehicles[k]["name"], key + ".name") + "'"));
  }
  return missions;
}

}  // namespace columba::mission
