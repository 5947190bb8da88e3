#include "mission_arguments.hpp"

#include <iostream>

#include "cli_support.hpp"
#include "columba/error.hpp"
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

// One vehicle of a fleet's report (docs/plugins.md, "Report keys", several paths) as a report of
// one path: the vehicle's own keys, with the fleet's geo and world (the no-fly circles).
nlohmann::json vehicle_report(const nlohmann::json& fleet, const nlohmann::json& vehicle) {
  nlohmann::json one = vehicle;
  for (const char* key : {"geo", "world"})
    if (fleet.contains(key)) one[key] = fleet[key];
  return one;
}

// Where vehicle `name`'s mission goes: FILE-NAME.EXT beside a single file, or the folder NAME in
// the folder of --format all.
std::filesystem::path vehicle_path(const std::filesystem::path& out, const std::string& name,
                                   bool single_file) {
  if (!single_file) return out / name;
  return out.parent_path() / (out.stem().string() + "-" + name + out.extension().string());
}

}  // namespace

void MissionArguments::write_to(const nlohmann::json& report, const std::string& where,
                                const std::filesystem::path& out) const {
  check(out);
  const auto formats = formats_for(out);
  if (report.contains("vehicles") && report["vehicles"].is_array()) {
    for (const nlohmann::json& vehicle : report["vehicles"]) {
      const std::string name = vehicle.value("name", std::string());
      if (name.empty()) throw usage_error(where + ": a vehicle of the report has no name");
      write_to(vehicle_report(report, vehicle), where + ", vehicle '" + name + "'",
               vehicle_path(out, name, formats.size() == 1));
    }
    return;
  }
  if (formats.size() == 1) return write(report, where, formats.front(), out);
  create_folder(out);
  for (const auto f : formats)
    write(report, where, f, out / (std::string("mission") + mission::extension(f)));
}

void MissionArguments::write(const nlohmann::json& report, const std::string& where,
                             mission::Format format, const std::filesystem::path& file) const {
  mission::ExportOptions resolved = options;
  resolved.altitude = altitude_reference();
  const auto written = mission::write_report_mission(report, where, format, resolved, file);
  std::cout << "wrote " << file.string() << " (" << mission::to_string(format) << ", "
            << written.vertices << " vertices, " << written.threats << " no-fly circles)\n";
}

}  // namespace columba::cli
