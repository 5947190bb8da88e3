// GeoJSON (RFC 7946): positions [longitude, latitude, height], the height in metres above the
// WGS 84 ellipsoid (§4), converted from mean sea level through the EGM96 geoid. Each path (every
// vehicle of a fleet) is a LineString feature named by its vehicle, with its speed_mps; each
// threat a Polygon feature.

#include <nlohmann/json.hpp>

#include "format_io.hpp"
#include "mission_reader.hpp"

namespace columba::mission {

namespace {

using nlohmann::json;

json path_feature(const Mission& m) {
  json coordinates = json::array(), amsl = json::array();
  for (const Vertex& v : m.path) {
    coordinates.push_back(
        {v.position.longitude_deg, v.position.latitude_deg, ellipsoidal_height(v.position)});
    amsl.push_back(v.position.amsl_m);
  }
  json properties = {{"name", m.name.empty() ? std::string("path") : m.name},
                     {"height", "metres above the WGS 84 ellipsoid (RFC 7946)"},
                     {"amsl_m", std::move(amsl)}};
  if (m.speed_mps) properties[kSpeedKey] = *m.speed_mps;
  return {{"type", "Feature"},
          {"geometry", {{"type", "LineString"}, {"coordinates", std::move(coordinates)}}},
          {"properties", std::move(properties)}};
}

json threat_feature(const NoFlyZone& z, std::size_t k) {
  json ring = json::array();
  for (const auto& p : z.ring) ring.push_back({p[1], p[0]});
  return {{"type", "Feature"},
          {"geometry", {{"type", "Polygon"}, {"coordinates", {std::move(ring)}}}},
          {"properties", {{"name", "threat " + std::to_string(k + 1)}, {"radius_m", z.radius_m}}}};
}

// A position: [longitude, latitude] or [longitude, latitude, height] of finite numbers; the
// path's (a LineString's) need the height.
void check_position(const JsonReader& reader, const json& position, const std::string& key,
                    bool path) {
  reader.array(position, key);
  if (position.size() < 2 || position.size() > 3 || (path && position.size() < 3))
    reader.fail(key, std::string(path ? "a position of the path must be [longitude, latitude, "
                                        "height]"
                                      : "a position must be [longitude, latitude[, height]]") +
                         " (got " + std::to_string(position.size()) + " values)");
  for (std::size_t j = 0; j < position.size(); ++j)
    reader.number(position[j], JsonReader::element(key, j));
}

// coordinates: a position, or arrays of them nested as deep as the geometry needs.
void check_coordinates(const JsonReader& reader, const json& value, const std::string& key,
                       bool path) {
  reader.array(value, key);
  if (value.empty() || !value[0].is_array()) return check_position(reader, value, key, path);
  for (std::size_t i = 0; i < value.size(); ++i)
    check_coordinates(reader, value[i], JsonReader::element(key, i), path);
}

// Every "coordinates" in the document, wherever it is (features, geometry collections), but in
// a feature's properties, which are free.
void check_geometries(const JsonReader& reader, const json& value, const std::string& key) {
  if (value.is_array()) {
    for (std::size_t i = 0; i < value.size(); ++i)
      check_geometries(reader, value[i], JsonReader::element(key, i));
    return;
  }
  if (!value.is_object()) return;
  if (value.contains("properties") && value["properties"].is_object() &&
      value["properties"].contains(kSpeedKey))  // a path's speed, read by GDAL as a field
    reader.number(value["properties"][kSpeedKey],
                  JsonReader::child(JsonReader::child(key, "properties"), kSpeedKey));
  if (value.contains("coordinates")) {
    const json& type = value.value("type", json());
    const bool path = type == "LineString" || type == "MultiLineString";
    check_coordinates(reader, value["coordinates"], JsonReader::child(key, "coordinates"), path);
  }
  for (const auto& member : value.items())
    if (member.key() != "coordinates" && member.key() != "properties")
      check_geometries(reader, member.value(), JsonReader::child(key, member.key().c_str()));
}

}  // namespace

void check_geojson_numbers(const MissionReader& reader, const std::string& text) {
  check_geometries(reader.json(), reader.json().parse(text), "");
}

std::string write_geojson(const std::vector<Mission>& missions, const ExportOptions&) {
  json features = json::array();
  for (const Mission& m : missions) features.push_back(path_feature(m));
  const auto& threats = missions.front().threats;
  for (std::size_t k = 0; k < threats.size(); ++k)
    features.push_back(threat_feature(threats[k], k));
  return json{{"type", "FeatureCollection"}, {"features", std::move(features)}}.dump(2) + "\n";
}

}  // namespace columba::mission
