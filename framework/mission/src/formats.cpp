#include "columba/mission/formats.hpp"

#include "columba/error.hpp"
#include "columba/internal/text_file.hpp"
#include "format_io.hpp"

namespace columba::mission {

void write_mission(const Mission& mission, Format format, const ExportOptions& options,
                   const std::filesystem::path& file) {
  options.validate();
  require_altitude_reference(format, options.altitude);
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
  write_text(file, text);
}

ImportedPath read_mission(const std::filesystem::path& file, Format format) {
  return read_mission_text(file.string(), read_text(file), format);
}

ImportedPath read_mission_text(const std::string& file, const std::string& text, Format format) {
  ImportedPath path;
  if (format == Format::kPlan) {
    path = read_plan(file, text);
  } else if (format == Format::kWpl) {
    path = read_wpl(file, text);
  } else {
    path = read_with_ogr(file, text, format);
  }
  if (path.vertices.size() < 2)
    throw usage_error("mission '" + file + "': a path needs at least a start and a goal (got " +
                      std::to_string(path.vertices.size()) + " points)");
  return path;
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
