#pragma once
// The missions of a fleet: several vehicles over one world, as a report of several paths gives
// them (docs/plugins.md, "Report keys", several paths: a "vehicles" array, each element a path
// report with its "name" and "speed").
//
//   format            a fleet's mission
//   plan, wpl         one file per vehicle NAME: FILE-NAME.EXT beside FILE (vehicle_file), as
//                     ground stations load one vehicle's plan at a time
//   kml, geojson,     one file FILE.EXT with every vehicle's path, each named by its vehicle
//   gpx               (a Placemark, a Feature's "name", an rte's <name>)
//
// Each vehicle's speed goes with its path (a MAV_CMD_DO_CHANGE_SPEED item, a "speed_mps"
// property, ExtendedData or extension), so that reading the files back gives every vehicle's
// flight in time, which the fleet's separation and arrival rows measure.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "columba/mission/formats.hpp"

namespace columba::mission {

// Whether the report is a fleet's: it has a "vehicles" array.
bool is_fleet_report(const nlohmann::json& report);

// One vehicle of a fleet's report as a report of one path: the vehicle's keys, with the fleet's
// "geo" and "world" (the no-fly circles).
nlohmann::json vehicle_report(const nlohmann::json& fleet, const nlohmann::json& vehicle);

// The missions of a fleet's report, one per element of "vehicles" in order, each named by the
// vehicle's "name" with its "speed"; `where` names the report in messages (mission_from_report's
// refusals, with the vehicle).
std::vector<Mission> missions_from_fleet_report(const nlohmann::json& report,
                                                const std::string& where);

// Whether one file of the format holds every vehicle of a fleet (KML, GeoJSON, GPX).
bool holds_fleet(Format format);

// Vehicle NAME's file of a fleet's mission FILE in a format of one vehicle a file:
// FILE-NAME.EXT beside FILE (dir/fleet.plan, "alpha" → dir/fleet-alpha.plan). A usage error
// naming `where` when NAME is no vehicle name as a fleet scenario has them (letters, digits,
// '-', '_' and '.', not starting with '.'), which could name another folder.
std::filesystem::path vehicle_file(const std::filesystem::path& file, const std::string& name,
                                   const std::string& where);

}  // namespace columba::mission
