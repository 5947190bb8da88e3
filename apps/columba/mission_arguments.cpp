#include "mission_arguments.hpp"

#include <iostream>

#include "columba/error.hpp"
#include "mission_library.hpp"

namespace columba::cli {

void MissionArguments::add_to(CLI::App& command) {
  command.add_option("--format", format,
                     "Mission format: plan, wpl, kml, geojson, gpx, or all (default: from the "
                     "file's extension)");
  command.add_option("--altitude", altitude,
                     "Altitude reference of .plan, .waypoints and .kml: amsl (default), home, "
                     "terrain");
  command
      .add_option("--vehicle", options.vehicle, "Plan vehicleType: multirotor, fixed_wing, vtol")
      ->capture_default_str();
  command.add_option("--firmware", options.firmware, "Plan firmwareType: px4, ardupilot, generic")
      ->capture_default_str();
  command.add_option("--cruise-speed", options.cruise_speed, "Plan cruiseSpeed (m/s)")
      ->capture_default_str();
  command.add_option("--hover-speed", options.hover_speed, "Plan hoverSpeed (m/s)")
      ->capture_default_str();
  command
      .add_option("--acceptance-radius", options.acceptance_radius_m,
                  "Waypoint acceptance radius (m; 0: the firmware's)")
      ->capture_default_str();
}

void MissionArguments::check(const std::filesystem::path& out) const {
  formats_for(out);
  if (!altitude.empty()) mission::parse_altitude_reference(altitude, "--altitude");
  options.validate();
}

std::vector<mission::Format> MissionArguments::formats_for(
    const std::filesystem::path& file) const {
  if (format == "all")
    return {mission::Format::kPlan, mission::Format::kWpl, mission::Format::kKml,
            mission::Format::kGeoJson, mission::Format::kGpx};
  if (!format.empty()) return {mission::parse_format(format, "--format")};
  return {mission::format_of(file)};
}

void MissionArguments::write_to(const nlohmann::json& report, const std::string& where,
                                const std::filesystem::path& out) const {
  const auto formats = formats_for(out);
  if (formats.size() == 1) return write(report, where, formats.front(), out);
  std::filesystem::create_directories(out);
  for (const auto f : formats)
    write(report, where, f, out / (std::string("mission") + mission::extension(f)));
}

void MissionArguments::write(const nlohmann::json& report, const std::string& where,
                             mission::Format format, const std::filesystem::path& file) const {
  mission::ExportOptions resolved = options;
  if (!altitude.empty())
    resolved.altitude = mission::parse_altitude_reference(altitude, "--altitude");
  const auto written = write_report_mission(report, where, format, resolved, file);
  std::cout << "wrote " << file.string() << " (" << mission::to_string(format) << ", "
            << written.vertices << " vertices, " << written.threats << " no-fly circles)\n";
}

}  // namespace columba::cli
