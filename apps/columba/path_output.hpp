#pragma once
// Path problems (uav_path, spso_uav) report their vertices; these helpers move paths between
// reports and CSV files of x,y,z lines.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "columba/problem.hpp"

namespace columba::cli {

// The path's vertices from a report: its "path" (every vertex), else "start", "waypoints" and
// "goal". A usage error naming the problem when the report has no path.
nlohmann::json path_from_report(const nlohmann::json& report, const std::string& problem);

// Writes the report's path as CSV with a header line "x,y,z".
void write_path_csv(const nlohmann::json& report, const std::string& problem,
                    const std::filesystem::path& file);

// The waypoints of a path file for problem.import_point: the points as they are when there are W
// of them (the problem's waypoints, start and goal excluded), or without the first and last when
// there are W + 2 and those lie on the problem's start and goal (within kEndpointTolerance of
// their size, per coordinate), as `run --path-out` writes a path. Anything else is a usage error
// naming `source` and what was expected. W, start and goal are read from the problem's report of
// the middle of its bounds; a problem whose report has no path takes the points as they are.
nlohmann::json waypoints_for_import(const nlohmann::json& points, const Problem& problem,
                                    const std::string& source);
inline constexpr double kEndpointTolerance = 1e-6;

// Reads x,y,z lines (an optional header line, '#' comments) into [[x, y, z], ...].
nlohmann::json read_points_csv(const std::filesystem::path& file);
// The same from the text of such a file; `source` names it in messages (usage errors).
nlohmann::json parse_points_csv(std::string_view text, const std::string& source);

}  // namespace columba::cli
