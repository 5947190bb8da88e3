#include "columba/mission/mission.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "columba/campaign/report_keys.hpp"
#include "columba/error.hpp"

namespace columba::mission {

namespace keys = campaign::report_keys;

namespace {

// Points on each no-fly circle's ring: a 1 km circle is then within 1.2 m of its polygon.
constexpr int kRingPoints = 72;

Eigen::Vector3d point(const nlohmann::json& p) {
  return {p[0].get<double>(), p[1].get<double>(), p[2].get<double>()};
}

std::vector<Eigen::Vector3d> path_of(const nlohmann::json& report, const std::string& where) {
  if (!report.is_object() || !report.contains(keys::start) || !report.contains(keys::goal) ||
      !report.contains(keys::waypoints) || !report[keys::waypoints].is_array())
    throw usage_error(where + ": the report has no path (\"start\", \"waypoints\", \"goal\")");
  std::vector<Eigen::Vector3d> path{point(report[keys::start])};
  for (const auto& p : report[keys::waypoints]) path.push_back(point(p));
  path.push_back(point(report[keys::goal]));
  return path;
}

std::vector<double> ground_of(const nlohmann::json& report, std::size_t count,
                              const std::string& where) {
  if (!report.contains(keys::ground) || !report[keys::ground].is_array() ||
      report[keys::ground].size() != count)
    throw usage_error(where + ": the report has no \"ground\" (the terrain under each of the " +
                      std::to_string(count) + " path vertices), which mission altitudes need");
  return report[keys::ground].get<std::vector<double>>();
}

NoFlyZone zone(const LocalFrame& frame, const nlohmann::json& threat) {
  const double x = threat.at("x").get<double>(), y = threat.at("y").get<double>();
  const double r = threat.at("radius").get<double>();
  const Geodetic centre = frame.to_geodetic({x, y, 0});
  NoFlyZone z{centre.latitude_deg, centre.longitude_deg, 1000.0 * r, {}};
  double twice_area = 0;  // of the ring in (longitude, latitude), positive when anticlockwise
  for (int k = 0; k <= kRingPoints; ++k) {
    const double a = 2 * std::numbers::pi * (k % kRingPoints) / kRingPoints;
    const Geodetic p = frame.to_geodetic({x + r * std::cos(a), y + r * std::sin(a), 0});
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
    const Geodetic p = frame.to_geodetic(path[j]);
    m.path.push_back({p, frame.altitude_m() + 1000.0 * ground[j]});
  }
  m.home = m.path.front().position;
  m.home.amsl_m = m.path.front().ground_amsl_m;
  if (report.contains(keys::world) && report[keys::world].contains("threats"))
    for (const auto& t : report[keys::world]["threats"]) m.threats.push_back(zone(frame, t));
  return m;
}

}  // namespace columba::mission
