// What the command line names in missions: formats, altitude references, vehicle and firmware
// types, and the export options' checks. No PROJ or GDAL here: the CLI links this file, while the
// writers and readers live in libcolumba_mission, opened on first use (mission/library.hpp).

#include <charconv>
#include <string>

#include "columba/error.hpp"
#include "format_io.hpp"

namespace columba::mission {

namespace {

struct Named {
  const char* name;
  Format format;
};
constexpr Named kFormats[] = {{"plan", Format::kPlan},
                              {"wpl", Format::kWpl},
                              {"kml", Format::kKml},
                              {"geojson", Format::kGeoJson},
                              {"gpx", Format::kGpx}};

}  // namespace

std::string exact(double value) {
  char buffer[32];
  return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, value).ptr);
}

Format parse_format(const std::string& name, const std::string& option) {
  for (const Named& f : kFormats)
    if (name == f.name) return f.format;
  throw usage_error(option + ": '" + name +
                    "' is not a mission format (plan, wpl, kml, geojson, gpx)");
}

const char* to_string(Format format) {
  for (const Named& f : kFormats)
    if (f.format == format) return f.name;
  return "?";
}

const char* extension(Format format) {
  switch (format) {
    case Format::kPlan:
      return ".plan";
    case Format::kWpl:
      return ".waypoints";
    case Format::kKml:
      return ".kml";
    case Format::kGeoJson:
      return ".geojson";
    case Format::kGpx:
      return ".gpx";
  }
  return "";
}

Format format_of(const std::filesystem::path& file) {
  const std::string ext = file.extension().string();
  if (ext == ".plan") return Format::kPlan;
  if (ext == ".waypoints" || ext == ".txt") return Format::kWpl;
  if (ext == ".kml") return Format::kKml;
  if (ext == ".geojson" || ext == ".json") return Format::kGeoJson;
  if (ext == ".gpx") return Format::kGpx;
  throw usage_error("mission '" + file.string() + "': cannot tell the format from the extension '" +
                    ext +
                    "' (.plan, .waypoints or .txt, .kml, .geojson or .json, .gpx); give --format");
}

AltitudeReference parse_altitude_reference(const std::string& text, const std::string& option) {
  if (text == "amsl") return AltitudeReference::kAmsl;
  if (text == "home") return AltitudeReference::kHome;
  if (text == "terrain") return AltitudeReference::kTerrain;
  throw usage_error(option + ": '" + text + "' is not an altitude reference (amsl, home, terrain)");
}

const char* to_string(AltitudeReference reference) {
  switch (reference) {
    case AltitudeReference::kAmsl:
      return "amsl";
    case AltitudeReference::kHome:
      return "home";
    case AltitudeReference::kTerrain:
      return "terrain";
  }
  return "?";
}

void ExportOptions::validate() const {
  vehicle_type(vehicle);
  firmware_type(firmware);
  if (!(cruise_speed > 0))
    throw usage_error("--cruise-speed must be > 0 (got " + exact(cruise_speed) + ")");
  if (!(hover_speed > 0))
    throw usage_error("--hover-speed must be > 0 (got " + exact(hover_speed) + ")");
  if (!(acceptance_radius_m >= 0))
    throw usage_error("--acceptance-radius must be >= 0 (got " + exact(acceptance_radius_m) + ")");
}

int vehicle_type(const std::string& vehicle) {
  if (vehicle == "multirotor") return 2;
  if (vehicle == "fixed_wing") return 1;
  if (vehicle == "vtol") return 22;
  throw usage_error("--vehicle: '" + vehicle +
                    "' is not a vehicle type (multirotor, fixed_wing, vtol)");
}

int firmware_type(const std::string& firmware) {
  if (firmware == "px4") return 12;
  if (firmware == "ardupilot") return 3;
  if (firmware == "generic") return 0;
  throw usage_error("--firmware: '" + firmware +
                    "' is not a firmware type (px4, ardupilot, generic)");
}

}  // namespace columba::mission
