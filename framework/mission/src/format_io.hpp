#pragma once
// The per-format writers and readers behind formats.hpp, and what they share. Internal to the
// mission library.

#include <string>

#include "columba/mission/formats.hpp"

namespace columba::mission {

// Shortest text that reads back to the same double (so no round trip loses a bit).
std::string exact(double value);

// Each writer returns the file's text; each reader takes the file (for messages) and its text.
std::string write_plan(const Mission& mission, const ExportOptions& options);
std::string write_wpl(const Mission& mission, const ExportOptions& options);
std::string write_kml(const Mission& mission, const ExportOptions& options);
std::string write_geojson(const Mission& mission, const ExportOptions& options);
std::string write_gpx(const Mission& mission, const ExportOptions& options);

ImportedPath read_plan(const std::string& file, const std::string& text);
ImportedPath read_wpl(const std::string& file, const std::string& text);
// KML, GeoJSON and GPX are read through GDAL's OGR drivers (LIBKML, GeoJSON, GPX), from the
// file's text, once its numbers have passed the check of its format (the drivers would read a
// bad one as 0): each a usage error naming the element or key.
ImportedPath read_with_ogr(const std::string& file, const std::string& text, Format format);
class MissionReader;
void check_kml_numbers(const MissionReader& reader, const std::string& text);
void check_gpx_numbers(const MissionReader& reader, const std::string& text);
void check_geojson_numbers(const MissionReader& reader, const std::string& text);

// The MAVLink numbers a .plan and a .waypoints file hold.
inline constexpr int kNavWaypoint = 16;  // MAV_CMD_NAV_WAYPOINT
inline constexpr int kNavTakeoff = 22;   // MAV_CMD_NAV_TAKEOFF
int vehicle_type(const std::string& vehicle);
int firmware_type(const std::string& firmware);
// Frames 0, 3, 10 (and their _INT twins 5, 6, 11) to a reference; a usage error naming `where`
// for any other.
AltitudeReference reference_of_frame(long long frame, const std::string& where);

}  // namespace columba::mission
