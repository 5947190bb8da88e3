#pragma once
// The parts of the scenario reader that a file holding several paths over one world reuses
// (uav_fleet's scenario): the world's keys, a point, a waypoint count and the start–goal check,
// each with the messages of scenario.cpp (file and key named).

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "json_reader.hpp"
#include "scenario.hpp"

namespace columba::uav {

// Reads the world of `root` into s (the caller sets s.source): name, terrain, threats, weights,
// bounds, clearance and the optional description, penalty, best_known_cost and geo. Leaves start,
// goal and waypoints alone; the caller checks the object's keys.
void read_world(const JsonReader& reader, const nlohmann::json& root,
                const std::filesystem::path& base_dir, Scenario& s);

// The member `name` of `object` (key "parent.name") as [x, y, z], finite and within
// kMaxScenarioLength.
Point3 read_point(const JsonReader& reader, const nlohmann::json& object, const std::string& parent,
                  const char* name);

// The member "waypoints" of `object`: an integer in [1, 100000].
int read_waypoints(const JsonReader& reader, const nlohmann::json& object,
                   const std::string& parent);

// start and goal must differ in x or y (the along-track axis points from start to goal); the
// message names goal_key.
void check_endpoints_apart(const JsonReader& reader, const Point3& start, const Point3& goal,
                           const std::string& goal_key);

}  // namespace columba::uav
