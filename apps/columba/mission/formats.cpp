#include "formats.hpp"

#include <charconv>
#include <fstream>
#include <sstream>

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

std::string read_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw usage_error("mission '" + file.string() + "': cannot read the file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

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

void write_mission(const Mission& mission, Format format, const ExportOptions& options,
                   const std::filesystem::path& file) {
  options.validate();
  std::string text;
  switch (format) {
    case Format::kPlan:
      text = write_plan(mission, options);
      break;
    case Format::kWpl:
      text = write_wpl(mission, options);
      break;
    case Format::kKml:
      text = write_kml(mission, options);
      break;
    case Format::kGeoJson:
      text = write_geojson(mission, options);
      break;
    case Format::kGpx:
      text = write_gpx(mission, options);
      break;
  }
  std::ofstream out(file, std::ios::binary);
  if (!out || !(out << text) || !out.flush())
    throw Error("mission '" + file.string() + "': cannot write the file");
}

ImportedPath read_mission(const std::filesystem::path& file, Format format) {
  ImportedPath path;
  if (format == Format::kPlan) {
    path = read_plan(file.string(), read_file(file));
  } else if (format == Format::kWpl) {
    path = read_wpl(file.string(), read_file(file));
  } else {
    if (!std::filesystem::is_regular_file(file))
      throw usage_error("mission '" + file.string() + "': cannot read the file");
    path = read_with_ogr(file.string(), format);
  }
  if (path.vertices.size() < 2)
    throw usage_error("mission '" + file.string() +
                      "': a path needs at least a start and a goal (got " +
                      std::to_string(path.vertices.size()) + " points)");
  return path;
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

AltitudeReference reference_of_frame(int frame, const std::string& where) {
  switch (frame) {
    case 0:
    case 5:
      return AltitudeReference::kAmsl;
    case 3:
    case 6:
      return AltitudeReference::kHome;
    case 10:
    case 11:
      return AltitudeReference::kTerrain;
    default:
      throw usage_error(where + ": MAV_FRAME " + std::to_string(frame) +
                        " is not a global frame with an altitude (0, 3, 10, or 5, 6, 11)");
  }
}

}  // namespace columba::mission
