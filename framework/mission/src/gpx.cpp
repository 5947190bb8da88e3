// GPX 1.1 (topografix.com/GPX/1/1): the path as a route, one rtept per vertex, ele in metres
// above mean sea level.

#include <sstream>

#include "format_io.hpp"

namespace columba::mission {

std::string write_gpx(const Mission& m, const ExportOptions&) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<gpx version=\"1.1\" creator=\"Columba\" xmlns=\"http://www.topografix.com/GPX/1/1\">\n"
      << "  <metadata><name>Columba mission</name>"
      << "<desc>ele: metres above mean sea level (EGM96)</desc></metadata>\n"
      << "  <rte>\n    <name>path</name>\n";
  for (std::size_t j = 0; j < m.path.size(); ++j) {
    const Geodetic& p = m.path[j].position;
    out << "    <rtept lat=\"" << exact(p.latitude_deg) << "\" lon=\"" << exact(p.longitude_deg)
        << "\"><ele>" << exact(p.amsl_m) << "</ele><name>P" << j << "</name></rtept>\n";
  }
  out << "  </rte>\n</gpx>\n";
  return out.str();
}

}  // namespace columba::mission
