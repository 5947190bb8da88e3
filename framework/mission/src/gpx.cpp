// GPX 1.1 (topografix.com/GPX/1/1): each path (every vehicle of a fleet) as a route named by its
// vehicle, one rtept per vertex, ele in metres above mean sea level; the vehicle's speed (m/s) in
// the route's extensions, <columba:speed_mps>.

#include <sstream>

#include "format_io.hpp"

namespace columba::mission {

namespace {

// The extension namespace of the vehicle's speed, which GPX 1.1 has no element for.
constexpr const char* kNamespace = "urn:columba:gpx:1";

void route(std::ostringstream& out, const Mission& m) {
  out << "  <rte>\n    <name>" << (m.name.empty() ? "path" : m.name) << "</name>\n";
  if (m.speed_mps)
    out << "    <extensions><columba:" << kSpeedKey << ">" << exact(*m.speed_mps)
        << "</columba:" << kSpeedKey << "></extensions>\n";
  for (std::size_t j = 0; j < m.path.size(); ++j) {
    const Geodetic& p = m.path[j].position;
    out << "    <rtept lat=\"" << exact(p.latitude_deg) << "\" lon=\"" << exact(p.longitude_deg)
        << "\"><ele>" << exact(p.amsl_m) << "</ele><name>P" << j << "</name></rtept>\n";
  }
  out << "  </rte>\n";
}

}  // namespace

std::string write_gpx(const std::vector<Mission>& missions, const ExportOptions&) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<gpx version=\"1.1\" creator=\"Columba\" xmlns=\"http://www.topografix.com/GPX/1/1\""
      << " xmlns:columba=\"" << kNamespace << "\">\n"
      << "  <metadata><name>Columba mission</name>"
      << "<desc>ele: metres above mean sea level (EGM96)</desc></metadata>\n";
  for (const Mission& m : missions) route(out, m);
  out << "</gpx>\n";
  return out.str();
}

}  // namespace columba::mission
