// KML 2.2 (OGC 07-147r2): each path (every vehicle of a fleet) as a Placemark with a LineString
// whose altitudeMode is written out — absolute (metres above mean sea level) or relativeToGround
// (metres above the terrain) — and each threat as a Polygon clamped to the ground.

#include <sstream>

#include "format_io.hpp"

namespace columba::mission {

namespace {

const char* altitude_mode(const ExportOptions& options) {
  switch (options.altitude.value_or(AltitudeReference::kAmsl)) {
    case AltitudeReference::kAmsl:
      return "absolute";
    case AltitudeReference::kTerrain:
      return "relativeToGround";
    case AltitudeReference::kHome:
      break;
  }
  require_altitude_reference(Format::kKml, options.altitude);  // throws: KML has no such mode
  return "absolute";
}

void threat(std::ostringstream& out, const NoFlyZone& z, std::size_t k) {
  out << "    <Placemark>\n      <name>threat " << k + 1 << "</name>\n"
      << "      <description>no-fly circle, radius " << exact(z.radius_m) << " m</description>\n"
      << "      <Polygon><altitudeMode>clampToGround</altitudeMode><outerBoundaryIs><LinearRing>"
         "<coordinates>";
  for (const auto& p : z.ring) out << exact(p[1]) << ',' << exact(p[0]) << ' ';
  out << "</coordinates></LinearRing></outerBoundaryIs></Polygon>\n    </Placemark>\n";
}

// The path's Placemark: named by its vehicle (a lone path: "path"), the speed as ExtendedData.
void path(std::ostringstream& out, const Mission& m, AltitudeReference ref, const char* mode) {
  out << "    <Placemark>\n      <name>" << (m.name.empty() ? "path" : m.name) << "</name>\n"
      << "      <description>altitudes in metres "
      << (ref == AltitudeReference::kAmsl ? "above mean sea level (EGM96)" : "above the terrain")
      << "</description>\n";
  if (m.speed_mps)
    out << "      <ExtendedData><Data name=\"" << kSpeedKey << "\"><value>" << exact(*m.speed_mps)
        << "</value></Data></ExtendedData>\n";
  out << "      <LineString>\n        <altitudeMode>" << mode
      << "</altitudeMode>\n        <coordinates>";
  for (const Vertex& v : m.path)
    out << exact(v.position.longitude_deg) << ',' << exact(v.position.latitude_deg) << ','
        << exact(m.height(v, ref)) << ' ';
  out << "</coordinates>\n      </LineString>\n    </Placemark>\n";
}

}  // namespace

std::string write_kml(const std::vector<Mission>& missions, const ExportOptions& options) {
  const char* mode = altitude_mode(options);
  const AltitudeReference ref = options.altitude.value_or(AltitudeReference::kAmsl);
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n  <Document>\n"
      << "    <name>Columba mission</name>\n";
  for (const Mission& m : missions) path(out, m, ref, mode);
  const auto& threats = missions.front().threats;
  for (std::size_t k = 0; k < threats.size(); ++k) threat(out, threats[k], k);
  out << "  </Document>\n</kml>\n";
  return out.str();
}

}  // namespace columba::mission
