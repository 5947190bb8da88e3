#include "columba/mission/formats.hpp"

#include <cmath>

#include "columba/error.hpp"
#include "columba/internal/text_file.hpp"
#include "columba/mission/fleet.hpp"
#include "format_io.hpp"
#include "mission_reader.hpp"

namespace columba::mission {

void write_mission(const Mission& mission, Format format, const ExportOptions& options,
                   const std::filesystem::path& file) {
  write_missions({mission}, format, options, file);
}

void write_missions(const std::vector<Mission>& missions, Format format,
                    const ExportOptions& options, const std::filesystem::path& file) {
  options.validate();
  require_altitude_reference(format, options.altitude);
  if (missions.empty() || (missions.size() > 1 && !holds_fleet(format)))
    throw usage_error(file.string() + ": a " + to_string(format) + " file holds one path (got " +
                      std::to_string(missions.size()) + "); write each vehicle its own file");
  std::string text;
  switch (format) {
    case Format::kPlan:
      text = write_plan(missions.front(), options);
      break;
    case Format::kWpl:
      text = write_wpl(missions.front(), options);
      break;
    case Format::kKml:
      text = write_kml(missions, options);
      break;
    case Format::kGeoJson:
      text = write_geojson(missions, options);
      break;
    case Format::kGpx:
      text = write_gpx(missions, options);
      break;
  }
  write_text(file, text);
}

ImportedPath read_mission(const std::filesystem::path& file, Format format) {
  return read_mission_text(file.string(), read_text(file), format);
}

ImportedPath read_mission_text(const std::string& file, const std::string& text, Format format) {
  return read_missions_text(file, text, format).front();
}

std::vector<ImportedPath> read_missions(const std::filesystem::path& file, Format format) {
  return read_missions_text(file.string(), read_text(file), format);
}

std::vector<ImportedPath> read_missions_text(const std::string& file, const std::string& text,
                                             Format format) {
  std::vector<ImportedPath> paths;
  if (format == Format::kPlan) {
    paths.push_back(read_plan(file, text));
  } else if (format == Format::kWpl) {
    paths.push_back(read_wpl(file, text));
  } else {
    paths = read_with_ogr(file, text, format);
  }
  for (const ImportedPath& path : paths)
    if (path.vertices.size() < 2)
      throw usage_error("mission '" + file + "': " + (path.item.empty() ? "" : path.item + ": ") +
                        "a path needs at least a start and a goal (got " +
                        std::to_string(path.vertices.size()) + " points)");
  return paths;
}

std::optional<double> path_speed(const MissionReader& reader, const std::string& where, double type,
                                 double speed_mps) {
  if (type != 0 && type != kGroundSpeed) return std::nullopt;  // climb or descent
  if (speed_mps == -1) return std::nullopt;
  if (!(speed_mps > 0) || !std::isfinite(speed_mps))
    reader.fail(where, "the speed (param2, m/s) must be positive and finite, or -1 (unchanged)");
  return speed_mps;
}

AltitudeReference reference_of_frame(long long frame, const std::string& where) {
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
