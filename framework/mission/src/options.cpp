// What the command line names in missions, read through the tables of formats.hpp and
// mission.hpp (columba/choice_names.hpp), and the export options' checks. No PROJ or GDAL here:
// the CLI links this file, while the writers and readers live in libcolumba_mission_io, opened
// on first use (loader.hpp).

#include <charconv>
#include <string>

#include "columba/error.hpp"
#include "format_io.hpp"

namespace columba::mission {

namespace {

// ".plan, .waypoints or .txt, ...": what format_of recognises.
std::string known_extensions() {
  std::string known;
  for (const FormatName& f : kFormats) {
    known += (known.empty() ? "" : ", ") + std::string(f.extension);
    if (f.other_extension != nullptr) known += std::string(" or ") + f.other_extension;
  }
  return known;
}

}  // namespace

std::string exact(double value) {
  char buffer[32];
  return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, value).ptr);
}

Format parse_format(const std::string& name, const std::string& option) {
  return entry_named(kFormats, name, option, "a mission format").value;
}

const char* to_string(Format format) { return name_of(kFormats, format); }

const char* extension(Format format) {
  for (const FormatName& f : kFormats)
    if (f.value == format) return f.extension;
  return "";
}

Format format_of(const std::filesystem::path& file) {
  const std::string ext = file.extension().string();
  for (const FormatName& f : kFormats)
    if (ext == f.extension || (f.other_extension != nullptr && ext == f.other_extension))
      return f.value;
  throw usage_error("mission '" + file.string() + "': cannot tell the format from the extension '" +
                    ext + "' (" + known_extensions() + "); give --format");
}

AltitudeReference parse_altitude_reference(const std::string& text, const std::string& option) {
  return entry_named(kAltitudeReferences, text, option, "an altitude reference").value;
}

const char* to_string(AltitudeReference reference) {
  return name_of(kAltitudeReferences, reference);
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
  return entry_named(kVehicleTypes, vehicle, "--vehicle", "a vehicle type").value;
}

int firmware_type(const std::string& firmware) {
  return entry_named(kFirmwareTypes, firmware, "--firmware", "a firmware type").value;
}

}  // namespace columba::mission
