#pragma once
// The commands' way into libcolumba_mission (mission/library.hpp), opened on the first call.

#include "library.hpp"

namespace columba::cli {

mission::library::Written write_report_mission(const nlohmann::json& report,
                                               const std::string& where, mission::Format format,
                                               const mission::ExportOptions& options,
                                               const std::filesystem::path& file);

Vector import_mission_file(const Problem& problem, const std::filesystem::path& file,
                           mission::Format format, const mission::ImportSettings& settings);

}  // namespace columba::cli
