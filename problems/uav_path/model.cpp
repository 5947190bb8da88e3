#include "model.hpp"

#include <algorithm>
#include <cmath>

#include "columba/error.hpp"
#include "json_reader.hpp"
#include "raster_terrain.hpp"

namespace columba::uav {

namespace {

std::shared_ptr<const Terrain> make_terrain(const Scenario& s) {
  if (const auto* analytic = std::get_if<AnalyticTerrainSpec>(&s.terrain)) {
    return std::make_shared<AnalyticTerrain>(*analytic);
  }
  const auto& spec = std::get<RasterTerrainSpec>(s.terrain);
  const double wall = std::max({s.z_max, s.start.z, s.goal.z}) + 1;
  return std::make_shared<RasterTerrain>(read_raster_terrain(spec, s.source), wall);
}

void check_endpoint(const Model& m, const Point3& p, const std::string& key) {
  const Scenario& s = m.scenario;
  if (!m.terrain->defined_at(p.x, p.y)) {
    throw usage_error("scenario '" + s.source + "': key '" + key + "': (" + format_number(p.x) +
                      ", " + format_number(p.y) + ") lies outside the terrain raster '" +
                      std::get<RasterTerrainSpec>(s.terrain).file.string() +
                      "' or next to a nodata cell");
  }
  const double ground = m.terrain->height(p.x, p.y);
  if (p.z < ground + s.clearance) {
    throw usage_error("scenario '" + s.source + "': key '" + key + "': z = " + format_number(p.z) +
                      " is below the terrain plus clearance (" + format_number(ground) + " + " +
                      format_number(s.clearance) + "), so no path could be feasible");
  }
  for (std::size_t k = 0; k < s.threats.size(); ++k) {
    const Threat& t = s.threats[k];
    if (std::hypot(p.x - t.x, p.y - t.y) < t.radius) {
      throw usage_error("scenario '" + s.source + "': key '" + key + "': the point lies inside " +
                        "threats[" + std::to_string(k) + "] (centre " + format_number(t.x) + ", " +
                        format_number(t.y) + ", radius " + format_number(t.radius) + ")");
    }
  }
}

}  // namespace

Model build_model(Scenario scenario, std::optional<int> waypoints,
                  const std::string& endpoint_parent) {
  Model m;
  m.scenario = std::move(scenario);
  const Scenario& s = m.scenario;
  m.waypoints = waypoints.value_or(s.waypoints);
  m.start = s.start;
  m.goal = s.goal;
  const double dx = s.goal.x - s.start.x, dy = s.goal.y - s.start.y;
  m.track_length = std::hypot(dx, dy);
  m.ex = dx / m.track_length;
  m.ey = dy / m.track_length;
  m.nx = -m.ey;
  m.ny = m.ex;
  for (const Threat& t : s.threats) {
    m.threat_x.push_back(t.x);
    m.threat_y.push_back(t.y);
    m.threat_radius.push_back(t.radius);
    m.threat_level.push_back(t.level);
  }
  m.c_length = s.weight_length;
  m.c_threat = s.weight_threat;
  m.c_altitude = s.weight_altitude;
  m.clearance = s.clearance;
  m.penalty = s.penalty;
  m.whole_segments = s.whole_segments;
  m.terrain = make_terrain(s);
  check_endpoint(m, m.start, JsonReader::child(endpoint_parent, "start"));
  check_endpoint(m, m.goal, JsonReader::child(endpoint_parent, "goal"));
  return m;
}

}  // namespace columba::uav
