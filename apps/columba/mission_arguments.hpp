#pragma once
// The options `run --mission-out` and `export` share: the format and what the writers need
// (columba/mission/formats.hpp, ExportOptions), and the write of one report as a mission file.
// Each list of names in --help comes from the mission library's tables
// (columba/choice_names.hpp).

#include <CLI/CLI.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "columba/mission/formats.hpp"

namespace columba::cli {

struct MissionArguments {
  std::string format;    // empty: from the file's extension
  std::string altitude;  // empty: the format's default
  mission::ExportOptions options;

  // Adds --format, --altitude, --vehicle, --firmware, --cruise-speed, --hover-speed,
  // --acceptance-radius.
  void add_to(CLI::App& command);

  // The option naming the mission file (`out_option`, given or not) against those of add_to: a
  // usage error when it is given empty, or when it is not given but one of them is (they would
  // be ignored).
  void require_target(const CLI::Option& out_option, const std::string& out) const;
  // Fails (a usage error naming the option) on a bad format, extension, altitude or option, for
  // every format that out will be written in, or when missions were not built, so a run stops
  // before it starts and nothing is written unless everything can be.
  void check(const std::filesystem::path& out) const;
  // The formats to write: --format's (all five for "all"), else the one of file's extension.
  std::vector<mission::Format> formats_for(const std::filesystem::path& file) const;
  // Writes the report's mission to out: one file in its format, or, for --format all, the
  // folder out with mission.plan, mission.waypoints, mission.kml, mission.geojson, mission.gpx.
  void write_to(const nlohmann::json& report, const std::string& where,
                const std::filesystem::path& out) const;
  // Writes the report's mission to file in format; prints one line per file written. A fleet's
  // report (a "vehicles" array, columba/mission/fleet.hpp) gives one file per vehicle,
  // FILE-NAME.EXT beside file, in .plan and .waypoints, and every vehicle in file in KML,
  // GeoJSON and GPX.
  void write(const nlohmann::json& report, const std::string& where, mission::Format format,
             const std::filesystem::path& file) const;

 private:
  std::optional<mission::AltitudeReference> altitude_reference() const;

  std::vector<const CLI::Option*> added_;  // by add_to, for require_target
};

}  // namespace columba::cli
