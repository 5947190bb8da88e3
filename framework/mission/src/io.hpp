#pragma once
// The entry points libcolumba_mission_io exports, under these aliases, with these signatures:
// loader.cpp (what the CLI links) calls them; io.cpp exports them
// (columba/internal/sibling_library.hpp).

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "columba/mission/formats.hpp"
#include "columba/mission/import.hpp"
#include "columba/mission/loader.hpp"

namespace columba::mission::io {

inline constexpr const char* kLibrary = "libcolumba_mission_io.so";
inline constexpr const char* kWriteReport = "columba_mission_write_report";
inline constexpr const char* kImport = "columba_mission_import";
inline constexpr const char* kWriteFleet = "columba_mission_write_fleet";
inline constexpr const char* kImportFleet = "columba_mission_import_fleet";

// mission_from_report, then write_mission.
Written write_report(const nlohmann::json& report, const std::string& where, Format format,
                     const ExportOptions& options, const std::filesystem::path& file);
// missions_from_fleet_report, then write_missions.
Written write_fleet(const nlohmann::json& report, const std::string& where, Format format,
                    const ExportOptions& options, const std::filesystem::path& file);

using WriteReport = decltype(write_report);
using Import = decltype(import_mission);

}  // namespace columba::mission::io
