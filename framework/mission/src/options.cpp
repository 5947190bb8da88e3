// What the command line names in missions, read through the tables of formats.hpp and
// mission.hpp (columba/choice_names.hpp), and the export options' checks. No PROJ or GDAL here:
// the CLI links this file, while the writers and readers live in libcolumba_mission_io, opened
// on first use (loader.hpp).

#include <charconv>
#include <string>

#include "columba/error.hpp"
#include "columba/mission/import.hpp"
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

// The ranges of the export options: a speed up to three times that of sound, an acceptance
// radius up to 10 km; beyond them a value is a typo, not a vehicle.
constexpr double kMaxSpeed = 1000;
constexpr double kMaxAcceptanceRadius = 10000;

// lowest < value <= highest (lowest <= value when `closed`); a usage error naming the option.
void require_in(double value, const char* option, double lowest, bool closed, double highest,
                const char* unit) {
  if ((closed ? value >= lowest : value > lowest) && value <= highest) return;
  throw usage_error(std::string(option) + " must be in " + (closed ? "[" : "(") + exact(lowest) +
                    ", " + exact(highest) + "] " + unit + " (got " + exact(value) + ")");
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
  require_in(cruise_speed, "--cruise-speed", 0, false, kMaxSpeed, "m/s");
  require_in(hover_speed, "--hover-speed", 0, false, kMaxSpeed, "m/s");
  require_in(acceptance_radius_m, "--acceptance-radius", 0, true, kMaxAcceptanceRadius, "m");
}

void require_altitude_reference(Format format, std::optional<AltitudeReference> reference) {
  if (!reference || *reference == AltitudeReference::kAmsl) return;
  const std::string given = std::string("--altitude ") + to_string(*reference) + ": ";
  if (format == Format::kGeoJson)
    throw usage_error(given +
                      "GeoJSON heights are above the WGS 84 ellipsoid (RFC 7946), no other");
  if (format == Format::kGpx)
    throw usage_error(given + "GPX elevations are above mean sea level, no other");
  if (format == Format::kKml && *reference == AltitudeReference::kHome)
    throw usage_error(given + "KML has no altitude mode relative to home; use amsl or terrain");
}

void ImportSettings::validate() const {
  require_in(endpoint_tolerance_m, "--endpoint-tolerance", 0, true, kMaxEndpointToleranceM, "m");
}

int vehicle_type(const std::string& vehicle) {
  return entry_named(kVehicleTypes, vehicle, "--vehicle", "a vehicle type").value;
}

int firmware_type(const std::string& firmware) {
  return entry_named(kFirmwareTypes, firmware, "--firmware", "a firmware type").value;
}

}  // namespace columba::mission
