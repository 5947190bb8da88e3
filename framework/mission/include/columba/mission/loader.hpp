#pragma once
// The way into libcolumba_mission_io, where the writers and readers live with PROJ and GDAL:
// each function opens it on its first call (columba/internal/sibling_library.hpp says why), so a
// process that writes and reads no mission never loads either.
//
// A Columba built without GDAL and PROJ has no libcolumba_mission_io: every function here then
// throws the one usage error that says missions were not built and how to build them.

#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "columba/mission/formats.hpp"
#include "columba/mission/import.hpp"

namespace columba::mission {

// What write_report_mission wrote.
struct Written {
  std::size_t vertices = 0;
  std::size_t threats = 0;
};

// Returns when this build has the mission writers and readers; otherwise throws the usage error
// "missions were not built ...", so a command can refuse before it does any work.
void require_missions();

// The mission of a report (mission_from_report; `where` names the report in messages), written
// to file in format (write_mission).
Written write_report_mission(const nlohmann::json& report, const std::string& where, Format format,
                             const ExportOptions& options, const std::filesystem::path& file);

// The missions of a fleet's report (missions_from_fleet_report), every vehicle written into the
// one file (write_missions: KML, GeoJSON, GPX); the vertices of every vehicle counted.
Written write_fleet_report_mission(const nlohmann::json& report, const std::string& where,
                                   Format format, const ExportOptions& options,
                                   const std::filesystem::path& file);

// import_fleet_mission: a fleet's mission files back to the fleet's decision vector.
Vector import_fleet_mission_file(const Problem& problem, const std::filesystem::path& file,
                                 Format format, const ImportSettings& settings);

// import_mission: a mission file back to the problem's decision vector.
Vector import_mission_file(const Problem& problem, const std::filesystem::path& file, Format format,
                           const ImportSettings& settings);

}  // namespace columba::mission
