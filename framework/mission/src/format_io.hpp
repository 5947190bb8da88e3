#pragma once
// The per-format writers and readers behind formats.hpp, and what they share. Internal to the
// mission library.

#include <optional>
#include <string>
#include <vector>

#include "columba/mission/formats.hpp"

namespace columba::mission {

class MissionReader;

// Shortest text that reads back to the same double (so no round trip loses a bit).
std::string exact(double value);

// Each writer returns the file's text; each reader takes the file (for messages) and its text.
std::string write_plan(const Mission& mission, const ExportOptions& options);
std::string write_wpl(const Mission& mission, const ExportOptions& options);
// The formats that hold several paths take every vehicle's mission (one for a lone path).
std::string write_kml(const std::vector<Mission>& missions, const ExportOptions& options);
std::string write_geojson(const std::vector<Mission>& missions, const ExportOptions& options);
std::string write_gpx(const std::vector<Mission>& missions, const ExportOptions& options);

ImportedPath read_plan(const std::string& file, const std::string& text);
ImportedPath read_wpl(const std::string& file, const std::string& text);
// KML, GeoJSON and GPX are read through GDAL's OGR drivers (LIBKML, GeoJSON, GPX), from the
// file's text, once its numbers have passed the check of its format (the drivers would read a
// bad one as 0): each a usage error naming the element or key. Every LineString of the file.
std::vector<ImportedPath> read_with_ogr(const std::string& file, const std::string& text,
                                        Format format);
void check_kml_numbers(const MissionReader& reader, const std::string& text);
void check_gpx_numbers(const MissionReader& reader, const std::string& text);
void check_geojson_numbers(const MissionReader& reader, const std::string& text);

// The MAVLink numbers a .plan and a .waypoints file hold.
inline constexpr int kNavWaypoint = 16;  // MAV_CMD_NAV_WAYPOINT
inline constexpr int kNavTakeoff = 22;   // MAV_CMD_NAV_TAKEOFF
// MAV_CMD_DO_CHANGE_SPEED: param1 the speed type (0 airspeed, 1 ground speed, 2 climb, 3
// descent), param2 the speed in m/s (-1: unchanged), param3 the throttle (-1: unchanged).
inline constexpr int kDoChangeSpeed = 178;
inline constexpr int kGroundSpeed = 1;
// The speed a MAV_CMD_DO_CHANGE_SPEED sets the path to, or nothing: a climb or descent speed, or
// -1 (unchanged). `where` names the item; a speed that is not positive and finite is refused.
std::optional<double> path_speed(const MissionReader& reader, const std::string& where, double type,
                                 double speed_mps);
// The name of the speed a KML Data, GeoJSON property and GPX extension hold.
inline constexpr const char* kSpeedKey = "speed_mps";
int vehicle_type(const std::string& vehicle);
int firmware_type(const std::string& firmware);
// Frames 0, 3, 10 (and their _INT twins 5, 6, 11) to a reference; a usage error naming `where`
// for any other.
AltitudeReference reference_of_frame(long long frame, const std::string& where);

}  // namespace columba::mission
