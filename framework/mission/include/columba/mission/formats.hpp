#pragma once
// Mission files: which formats, how each is written and read back.
//
//   format   extension   path                               altitudes
//   plan     .plan       QGroundControl Plan (JSON): take-off MAV_FRAME of --altitude
//                        + one MAV_CMD_NAV_WAYPOINT each    (0 AMSL, 3 home, 10 terrain)
//   wpl      .waypoints  MAVLink "QGC WPL 110" text         the same frames
//            .txt
//   kml      .kml        a LineString, threats as polygons  altitudeMode absolute (AMSL) or
//                                                           relativeToGround (terrain)
//   geojson  .geojson    RFC 7946 LineString [lon, lat, h]  h above the WGS 84 ellipsoid
//            .json
//   gpx      .gpx        GPX 1.1 route (rte/rtept)           ele: AMSL
//
// Every file also says its reference in words (a description, a property or a comment).

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "columba/mission/mission.hpp"

namespace columba::mission {

enum class Format { kPlan, kWpl, kKml, kGeoJson, kGpx };

// Each format's name, the extension it is written with, and another it is recognised by.
struct FormatName {
  const char* name;
  Format value;
  const char* extension;
  const char* other_extension;  // nullptr: none
};
inline constexpr FormatName kFormats[] = {{"plan", Format::kPlan, ".plan", nullptr},
                                          {"wpl", Format::kWpl, ".waypoints", ".txt"},
                                          {"kml", Format::kKml, ".kml", nullptr},
                                          {"geojson", Format::kGeoJson, ".geojson", ".json"},
                                          {"gpx", Format::kGpx, ".gpx", nullptr}};

// A name of kFormats; a usage error naming `option` and the names otherwise.
Format parse_format(const std::string& name, const std::string& option);
// From the extension of file; a usage error listing the known ones when it is none of them.
Format format_of(const std::filesystem::path& file);
const char* to_string(Format format);
const char* extension(Format format);

// The plan's vehicleType, MAVLink's MAV_TYPE: 2 MAV_TYPE_QUADROTOR, 22 MAV_TYPE_VTOL_FIXEDROTOR.
inline constexpr Named<int> kVehicleTypes[] = {{"multirotor", 2}, {"fixed_wing", 1}, {"vtol", 22}};
// The plan's firmwareType, MAVLink's MAV_AUTOPILOT.
inline constexpr Named<int> kFirmwareTypes[] = {{"px4", 12}, {"ardupilot", 3}, {"generic", 0}};

// What the writers need beyond the mission. Names and numbers are QGroundControl's.
struct ExportOptions {
  std::string vehicle = "multirotor";  // a name of kVehicleTypes
  std::string firmware = "px4";        // a name of kFirmwareTypes
  double cruise_speed = 15;  // m/s, forward speed of fixed-wing and VTOL vehicles (QGC's default)
  double hover_speed = 5;    // m/s, forward speed of multirotors (QGC's default)
  // Waypoint acceptance radius, param2 of MAV_CMD_NAV_WAYPOINT; 0 leaves it to the firmware.
  double acceptance_radius_m = 0;
  // Unset: each format's own default (plan, wpl, kml: AMSL). GeoJSON and GPX fix their reference
  // by their standards and refuse another.
  std::optional<AltitudeReference> altitude;

  // Throws a usage error naming the option (with its --flag) when a value is out of range.
  void validate() const;
};

// Throws the usage error naming --altitude when `format` cannot hold altitudes of `reference`
// (GeoJSON and GPX: AMSL only; KML: not relative to home), so that a command checks every format
// it will write before it writes any.
void require_altitude_reference(Format format, std::optional<AltitudeReference> reference);

// Writes the mission in the given format.
void write_mission(const Mission& mission, Format format, const ExportOptions& options,
                   const std::filesystem::path& file);
// Writes several vehicles' missions into one file of a format that holds several (KML, GeoJSON,
// GPX: columba/mission/fleet.hpp), each path named by its mission's name, the threats once (the
// first mission's); a usage error for a format of one path a file.
void write_missions(const std::vector<Mission>& missions, Format format,
                    const ExportOptions& options, const std::filesystem::path& file);

// Reads the path of a mission file of any format; a usage error naming the file, the item and
// the key on anything malformed (a number that is not one, a JSON value of the wrong type, a
// vertex off the Earth or beyond a height of 1000 km).
ImportedPath read_mission(const std::filesystem::path& file, Format format);
// The same from the file's text; `file` names it in messages.
ImportedPath read_mission_text(const std::string& file, const std::string& text, Format format);
// Every path of the file, in the file's order, each with its name and speed where the file gives
// them: a .plan or .waypoints holds one, a KML, GeoJSON or GPX file each LineString (route,
// track) it has. The same refusals as read_mission, each naming the path.
std::vector<ImportedPath> read_missions(const std::filesystem::path& file, Format format);
std::vector<ImportedPath> read_missions_text(const std::string& file, const std::string& text,
                                             Format format);

}  // namespace columba::mission
