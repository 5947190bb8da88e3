#pragma once
// A mission: a path on the Earth that a ground station can load, built from a problem's report
// alone (report_keys.hpp: the path, "ground", "geo", "world".threats), so the writers know
// nothing of any one problem.
//
// The path's vertices are P_0 = start … P_{W+1} = goal. Every writer flies them in order: the
// vehicle stands at home (the ground under the start), takes off to P_0, then flies to P_1 …
// P_{W+1}. Each altitude is written with its reference (AltitudeReference); heights above
// terrain come from the problem's own terrain under each vertex ("ground"), not a plotting grid.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "columba/choice_names.hpp"
#include "columba/mission/geodesy.hpp"

namespace columba::mission {

// The vertical datum of the altitudes a file holds, as MAVLink's MAV_FRAME numbers them.
enum class AltitudeReference {
  kAmsl = 0,     // MAV_FRAME_GLOBAL: metres above mean sea level
  kHome = 3,     // MAV_FRAME_GLOBAL_RELATIVE_ALT: metres above the home position
  kTerrain = 10  // MAV_FRAME_GLOBAL_TERRAIN_ALT: metres above the terrain under the point
};
inline constexpr Named<AltitudeReference> kAltitudeReferences[] = {
    {"amsl", AltitudeReference::kAmsl},
    {"home", AltitudeReference::kHome},
    {"terrain", AltitudeReference::kTerrain}};
// A name of kAltitudeReferences; a usage error naming `option` and the names otherwise.
AltitudeReference parse_altitude_reference(const std::string& text, const std::string& option);
const char* to_string(AltitudeReference reference);

struct Vertex {
  Geodetic position;
  double ground_amsl_m = 0;  // the terrain under it
};

// A threat's no-fly cylinder: centre, radius on the ground, and the circle as a closed,
// anticlockwise ring of (latitude, longitude) for formats that only hold polygons (the circle
// drawn in the local frame, where the cost measures it).
struct NoFlyZone {
  double latitude_deg = 0, longitude_deg = 0, radius_m = 0;
  std::vector<std::array<double, 2>> ring;
};

struct Mission {
  std::string name;          // a fleet's vehicle (the report's "name"); empty for a lone path
  std::vector<Vertex> path;  // P_0 .. P_{W+1}
  std::vector<NoFlyZone> threats;
  Geodetic home;  // the ground under P_0
  // The vehicle's constant speed along its path (the report's "speed", km/s, in m/s), where the
  // problem gives one (a fleet's vehicles); written as a speed change before the first waypoint.
  std::optional<double> speed_mps;

  double height(const Vertex& v, AltitudeReference reference) const;
};

// The mission of a report. `where` names the report in messages. A usage error when the report
// has no path, or no "geo" (the message names the scenario key to add), or no "ground".
Mission mission_from_report(const nlohmann::json& report, const std::string& where);

// The local frame of a report's "geo", with the same refusal as mission_from_report.
LocalFrame frame_from_report(const nlohmann::json& report, const std::string& where);

// What a mission file holds once read: its path vertices in order (take-off position first),
// each with the reference its altitude is given in, and the home altitude where the file states
// one.
struct ImportedVertex {
  double latitude_deg = 0, longitude_deg = 0, height_m = 0;
  AltitudeReference reference = AltitudeReference::kAmsl;
  std::string item;  // where the file holds it, for messages: "mission.items[3]", "line 5"
};
struct ImportedPath {
  std::vector<ImportedVertex> vertices;
  std::optional<double> home_amsl_m;
  std::string name;                 // the path's name, where the format has one (KML, GeoJSON, GPX)
  std::optional<double> speed_mps;  // the speed the file sets, where it sets one
  std::string item;                 // the path in the file, for messages: "path 1", "rte 0"
};

}  // namespace columba::mission
