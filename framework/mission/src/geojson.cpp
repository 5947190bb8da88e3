// GeoJSON (RFC 7946): positions [longitude, latitude, height], the height in metres above the
// WGS 84 ellipsoid (§4), converted from mean sea level through the EGM96 geoid. The path is a
// LineString feature; each threat a Polygon feature.

#include <nlohmann/json.hpp>

#include "columba/error.hpp"
#include "format_io.hpp"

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
  return {{"type", "Feature"},
          {"geometry", {{"type", "LineString"}, {"coordinates", std::move(coordinates)}}},
          {"properties",
           {{"name", "path"},
            {"height", "metres above the WGS 84 ellipsoid (RFC 7946)"},
            {"amsl_m", std::move(amsl)}}}};
}

json threat_feature(const NoFlyZone& z, std::size_t k) {
  json ring = json::array();
  for (const auto& p : z.ring) ring.push_back({p[1], p[0]});
  return {{"type", "Feature"},
          {"geometry", {{"type", "Polygon"}, {"coordinates", {std::move(ring)}}}},
          {"properties", {{"name", "threat " + std::to_string(k + 1)}, {"radius_m", z.radius_m}}}};
}

}  // namespace

std::string write_geojson(const Mission& m, const ExportOptions& options) {
  if (options.altitude && *options.altitude != AltitudeReference::kAmsl)
    throw usage_error(std::string("--altitude ") + to_string(*options.altitude) +
                      ": GeoJSON heights are above the WGS 84 ellipsoid (RFC 7946), no other");
  json features = json::array({path_feature(m)});
  for (std::size_t k = 0; k < m.threats.size(); ++k)
    features.push_back(threat_feature(m.threats[k], k));
  return json{{"type", "FeatureCollection"}, {"features", std::move(features)}}.dump(2) + "\n";
}

}  // namespace columba::mission
