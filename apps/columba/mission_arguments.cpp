#include "mission_arguments.hpp"

#include <iostream>

#include "cli_support.hpp"
#include "columba/error.hpp"
#include "columba/mission/fleet.hpp"
#include "columba/mission/loader.hpp"

namespace columba::cli {

void MissionArguments::add_to(CLI::App& command) {
  using columba::names_of;
  added_ = {
      command.add_option("--format", format,
                         "Mission format: " + names_of(mission::kFormats) +
                             ", or all (default: from the file's extension)"),
      command.add_option("--altitude", altitude,
                         "Altitude reference of .plan, .waypoints and .kml: " +
                             names_of(mission::kAltitudeReferences) + " (default: amsl)"),
      command
          .add_option("--vehicle", options.vehicle,
                      "Plan vehicleType: " + names_of(mission::kVehicleTypes))
          ->capture_default_str(),
      command
          .add_option("--firmware", options.firmware,
                      "Plan firmwareType: " + names_of(mission::kFirmwareTypes))
          ->capture_default_str(),
      command
          .add_option("--cruise-speed", options.cruise_speed, "Plan cruiseSpeed (m/s, (0, 1000])")
          ->capture_default_str(),
      command.add_option("--hover-speed", options.hover_speed, "Plan hoverSpeed (m/s, (0, 1000])")
          ->capture_default_str(),
      command
          .add_option("--acceptance-radius", options.acceptance_radius_m,
                      "Waypoint acceptance radius (m, [0, 10000]; 0: the firmware's)")
          ->capture_default_str()};
}

void MissionArguments::require_target(const CLI::Option& out_option, const std::string& out) const {
  if (out_option.count() > 0 && out.empty())
    throw usage_error(out_option.get_name() + " needs a file or folder name (got '')");
  if (out_option.count() > 0) return;
  for (const CLI::Option* option : added_)
    if (option->count() > 0)
      throw usage_error(option->get_name() + " says how to write a mission, but no " +
                        out_option.get_name() + " asks for one");
}

std::optional<mission::AltitudeReference> MissionArguments::altitude_reference() const {
  if (altitude.empty()) return std::nullopt;
  return mission::parse_altitude_reference(altitude, "--altitude");
}

void MissionArguments::check(const std::filesystem::path& out) const {
  mission::require_missions();
  const auto reference = altitude_reference();
  for (const auto f : formats_for(out)) mission::require_altitude_reference(f, reference);
  options.validate();
}

std::vector<mission::Format> MissionArguments::formats_for(
    const std::filesystem::path& file) const {
  if (format == "all") {
    std::vector<mission::Format> all;
    for (const auto& f : mission::kFormats) all.push_back(f.value);
    return all;
  }
  if (!format.empty()) return {mission::parse_format(format, "--format")};
  return {mission::format_of(file)};
}

namespace {

void say_written(const std::filesystem::path& file, mission::Format format,
                 const mission::Written& written, const std::string& vehicles) {
  std::cout << "wrote " << file.string() << " (" << mission::to_string(format) << ", " << vehicles
            << written.vertices << " vertices, " << written.threats << " no-fly circles)\n";
}

}  // namespace

void MissionArguments::write_to(const nlohmann::json& report, const std::string& where,
                                const std::filesystem::path& out) const {
  check(out);
  const auto formats = formats_for(out);
  if (formats.size() == 1) return write(report, where, formats.front(), out);
  create_folder(out);
  for (const auto f : formats)
    write(report, where, f, out / (std::string("mission") + mission::extension(f)));
}

void MissionArguments::write(const nlohmann::json& report, const std::string& where,
                             mission::Format format, const std::filesystem::path& file) const {
  mission::ExportOptions resolved = options;
  resolved.altitude = altitude_reference();
  if (!mission::is_fleet_report(report)) {
    say_written(file, format, mission::write_report_mission(report, where, format, resolved, file),
                "");
    return;
  }
  const nlohmann::json& vehicles = report["vehicles"];
  if (mission::holds_fleet(format)) {
    say_written(file, format,
                mission::write_fleet_report_mission(report, where, format, resolved, file),
                std::to_string(vehicles.size()) + " vehicles, ");
    return;
  }
  for (const nlohmann::json& vehicle : vehicles) {
    const std::string name =
        vehicle.is_object() && vehicle.contains("name") && vehicle["name"].is_string()
            ? vehicle["name"].get<std::string>()
            : std::string();
    const auto own = mission::vehicle_file(file, name, where);
    say_written(
        own, format,
        mission::write_report_mission(mission::vehicle_report(report, vehicle),
                                      where + ", vehicle '" + name + "'", format, resolved, own),
        "");
  }
}

}  // namespace columba::cli
