// MAVLink's plain-text mission (mavlink.io, "File Formats"): a line "QGC WPL 110", then one item
// per line, tab-separated: INDEX CURRENT FRAME COMMAND P1 P2 P3 P4 LATITUDE LONGITUDE ALTITUDE
// AUTOCONTINUE. Item 0 is the home position (AMSL), as QGroundControl and Mission Planner write it.

#include <algorithm>
#include <sstream>
#include <vector>

#include "columba/error.hpp"
#include "format_io.hpp"
#include "mission_reader.hpp"

namespace columba::mission {

namespace {

struct Params {
  double param1 = 0, param2 = 0, param3 = 0;
};

void line(std::ostringstream& out, int index, int current, int frame, int command, Params params,
          double latitude, double longitude, double altitude) {
  out << index << '\t' << current << '\t' << frame << '\t' << command << '\t'
      << exact(params.param1) << '\t' << exact(params.param2) << '\t' << exact(params.param3)
      << "\t0\t" << exact(latitude) << '\t' << exact(longitude) << '\t' << exact(altitude)
      << "\t1\n";
}

// The twelve fields of an item line, in order.
enum Field {
  kIndex,
  kCurrent,
  kFrame,
  kCommand,
  kParam1,
  kLatitude = 8,
  kLongitude,
  kAltitude,
  kAutocontinue
};
constexpr std::size_t kFieldCount = 12;
constexpr const char* kFieldNames[kFieldCount] = {
    "INDEX",  "CURRENT", "FRAME",    "COMMAND",   "PARAM1",   "PARAM2",
    "PARAM3", "PARAM4",  "LATITUDE", "LONGITUDE", "ALTITUDE", "AUTOCONTINUE"};

std::vector<std::string_view> tokens(std::string_view row) {
  std::vector<std::string_view> out;
  for (std::size_t at = 0;;) {
    at = row.find_first_not_of(" \t\r", at);
    if (at == std::string_view::npos) return out;
    const std::size_t end = std::min(row.find_first_of(" \t\r", at), row.size());
    out.push_back(row.substr(at, end - at));
    at = end;
  }
}

// One item line: the integers as integers (16, never 16.5), the coordinates as finite numbers.
// PARAM1..4 are numbers of any value (a NaN param4 is MAVLink's "leave the yaw"); none is read.
struct Item {
  long long index, frame, command;
  double latitude, longitude, altitude;
  double param1, param2;
};

Item item_of(const MissionReader& reader, const std::string& where, std::string_view row) {
  const std::vector<std::string_view> f = tokens(row);
  if (f.size() != kFieldCount)
    reader.fail(where,
                "expected 12 fields (INDEX CURRENT FRAME COMMAND PARAM1..4 LATITUDE "
                "LONGITUDE ALTITUDE AUTOCONTINUE), got " +
                    std::to_string(f.size()));
  double params[4];
  for (std::size_t k = kParam1; k < kLatitude; ++k)
    params[k - kParam1] = reader.parameter(f[k], where, kFieldNames[k]);
  for (const Field k : {kCurrent, kAutocontinue}) reader.integer(f[k], where, kFieldNames[k]);
  return {reader.integer(f[kIndex], where, kFieldNames[kIndex]),
          reader.integer(f[kFrame], where, kFieldNames[kFrame]),
          reader.integer(f[kCommand], where, kFieldNames[kCommand]),
          reader.number(f[kLatitude], where, kFieldNames[kLatitude]),
          reader.number(f[kLongitude], where, kFieldNames[kLongitude]),
          reader.number(f[kAltitude], where, kFieldNames[kAltitude]),
          params[0],
          params[1]};
}

}  // namespace

std::string write_wpl(const Mission& m, const ExportOptions& options) {
  const AltitudeReference ref = options.altitude.value_or(AltitudeReference::kAmsl);
  const int frame = static_cast<int>(ref);
  std::ostringstream out;
  out << "QGC WPL 110\n";
  line(out, 0, 1, 0, kNavWaypoint, {}, m.home.latitude_deg, m.home.longitude_deg, m.home.amsl_m);
  const Vertex& start = m.path.front();
  line(out, 1, 0, frame, kNavTakeoff, {}, start.position.latitude_deg, start.position.longitude_deg,
       m.height(start, ref));
  int index = 2;
  // The speed change in MAV_FRAME_MISSION (2), which has no position.
  if (m.speed_mps)
    line(out, index++, 0, 2, kDoChangeSpeed, {kGroundSpeed, *m.speed_mps, -1}, 0, 0, 0);
  for (std::size_t j = 1; j < m.path.size(); ++j) {
    const Vertex& v = m.path[j];
    line(out, index++, 0, frame, kNavWaypoint, {0, options.acceptance_radius_m, 0},
         v.position.latitude_deg, v.position.longitude_deg, m.height(v, ref));
  }
  return out.str();
}

ImportedPath read_wpl(const std::string& file, const std::string& text) {
  const MissionReader reader(file);
  std::istringstream lines(text);
  std::string header;
  std::getline(lines, header);
  if (!header.empty() && header.back() == '\r') header.pop_back();
  if (header.rfind("QGC WPL ", 0) != 0) reader.fail("line 1", "expected the header 'QGC WPL 110'");
  ImportedPath path;
  std::string row;
  for (int number = 2; std::getline(lines, row); ++number) {
    if (row.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string where = "line " + std::to_string(number);
    const Item item = item_of(reader, where, row);
    const auto reference = [&] {
      return reference_of_frame(item.frame, "mission '" + file + "': " + where + ": FRAME");
    };
    if (item.index == 0) {  // home
      if (reference() != AltitudeReference::kAmsl)
        reader.fail(where, "the home item (INDEX 0) must be in FRAME 0 (AMSL)");
      path.home_amsl_m =
          reader
              .vertex(where, item.latitude, item.longitude, item.altitude, AltitudeReference::kAmsl)
              .height_m;
      continue;
    }
    if (item.command == kDoChangeSpeed) {
      if (const auto speed = path_speed(reader, where, item.param1, item.param2))
        path.speed_mps = speed;
      continue;
    }
    if (item.command != kNavWaypoint && item.command != kNavTakeoff) continue;
    path.vertices.push_back(
        reader.vertex(where, item.latitude, item.longitude, item.altitude, reference()));
  }
  return path;
}

}  // namespace columba::mission
