#pragma once
// The entry points libcolumba_mission exports, under these aliases, with these signatures. The
// writers and readers need PROJ and GDAL, which cost more to load than most commands take to run
// (columba/sibling_library.hpp), so the CLI links only mission/options.cpp and opens this library
// the first time a command writes or reads a mission (apps/columba/mission_library.cpp).

#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "formats.hpp"
#include "import.hpp"

namespace columba::mission::library {

inline constexpr const char* kFile = "libcolumba_mission.so";
inline constexpr const char* kWriteReport = "columba_mission_write_report";
inline constexpr const char* kImport = "columba_mission_import";

// What write_report wrote.
struct Written {
  std::size_t vertices = 0;
  std::size_t threats = 0;
};

// The mission of a report (mission_from_report; `where` names the report in messages), written
// to file in format (write_mission).
Written write_report(const nlohmann::json& report, const std::string& where, Format format,
                     const ExportOptions& options, const std::filesystem::path& file);

using WriteReport = decltype(write_report);
using Import = decltype(import_mission);

}  // namespace columba::mission::library
