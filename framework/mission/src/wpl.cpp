// MAVLink's plain-text mission (mavlink.io, "File Formats"): a line "QGC WPL 110", then one item
// per line, tab-separated: INDEX CURRENT FRAME COMMAND P1 P2 P3 P4 LATITUDE LONGITUDE ALTITUDE
// AUTOCONTINUE. Item 0 is the home position (AMSL), as QGroundControl and Mission Planner write it.

#include <charconv>
#include <sstream>
#include <vector>

#include "columba/error.hpp"
#include "format_io.hpp"

namespace columba::mission {

namespace {

void line(std::ostringstream& out, int index, int current, int frame, int command, double param2,
          double latitude, double longitude, double altitude) {
  out << index << '\t' << current << '\t' << frame << '\t' << command << "\t0\t" << exact(param2)
      << "\t0\t0\t" << exact(latitude) << '\t' << exact(longitude) << '\t' << exact(altitude)
      << "\t1\n";
}

[[noreturn]] void fail(const std::string& file, int number, const std::string& what) {
  throw usage_error("mission '" + file + "':" + std::to_string(number) + ": " + what);
}

std::vector<double> fields(const std::string& file, int number, const std::string& text) {
  std::istringstream in(text);
  std::vector<double> values;
  std::string token;
  while (in >> token) {
    double v = 0;
    const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), v);
    if (error != std::errc() || end != token.data() + token.size())
      fail(file, number, "'" + token + "' is not a number");
    values.push_back(v);
  }
  if (values.size() != 12)
    fail(file, number, "expected 12 fields, got " + std::to_string(values.size()));
  return values;
}

}  // namespace

std::string write_wpl(const Mission& m, const ExportOptions& options) {
  const AltitudeReference ref = options.altitude.value_or(AltitudeReference::kAmsl);
  const int frame = static_cast<int>(ref);
  std::ostringstream out;
  out << "QGC WPL 110\n";
  line(out, 0, 1, 0, kNavWaypoint, 0, m.home.latitude_deg, m.home.longitude_deg, m.home.amsl_m);
  const Vertex& start = m.path.front();
  line(out, 1, 0, frame, kNavTakeoff, 0, start.position.latitude_deg, start.position.longitude_deg,
       m.height(start, ref));
  for (std::size_t j = 1; j < m.path.size(); ++j) {
    const Vertex& v = m.path[j];
    line(out, static_cast<int>(j) + 1, 0, frame, kNavWaypoint, options.acceptance_radius_m,
         v.position.latitude_deg, v.position.longitude_deg, m.height(v, ref));
  }
  return out.str();
}

ImportedPath read_wpl(const std::string& file, const std::string& text) {
  std::istringstream lines(text);
  std::string header;
  std::getline(lines, header);
  if (!header.empty() && header.back() == '\r') header.pop_back();
  if (header.rfind("QGC WPL ", 0) != 0) fail(file, 1, "expected the header 'QGC WPL 110'");
  ImportedPath path;
  std::string row;
  for (int number = 2; std::getline(lines, row); ++number) {
    if (row.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::vector<double> f = fields(file, number, row);
    const int index = static_cast<int>(f[0]), frame = static_cast<int>(f[2]);
    const int command = static_cast<int>(f[3]);
    if (index == 0) {  // home
      if (reference_of_frame(frame, "mission '" + file + "'") != AltitudeReference::kAmsl)
        fail(file, number, "the home item (index 0) must be in frame 0 (AMSL)");
      path.home_amsl_m = f[10];
      continue;
    }
    if (command != kNavWaypoint && command != kNavTakeoff) continue;
    path.vertices.push_back(
        {f[8], f[9], f[10],
         reference_of_frame(frame, "mission '" + file + "':" + std::to_string(number))});
  }
  return path;
}

}  // namespace columba::mission
