#include "fleet_scenario.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>
#include <set>

#include "json_reader.hpp"
#include "scenario_parts.hpp"

namespace columba::fleet {

namespace {

using nlohmann::json;
using uav::JsonReader;

// Speeds in km/s: above the escape velocity (11 km/s) is no aircraft, and the bound keeps every
// arrival time and time sample finite.
constexpr double kMaxSpeed = 1e3;

SpeedRange read_speed(const JsonReader& reader, const json& object, const std::string& parent) {
  const std::string key = JsonReader::child(parent, "speed");
  const json& speed = object.at("speed");
  reader.expect_object(speed, key, {"min", "max"});
  SpeedRange range;
  range.min = reader.number(speed, key, "min");
  range.max = reader.number(speed, key, "max");
  reader.require_positive(range.min, JsonReader::child(key, "min"));
  reader.require_magnitude(range.max, JsonReader::child(key, "max"), kMaxSpeed);
  if (!(range.min < range.max)) {
    reader.fail(key, "min must be < max (got min = " + uav::format_number(range.min) +
                         ", max = " + uav::format_number(range.max) +
                         "); for a nearly fixed speed give a narrow range");
  }
  return range;
}

VehicleSpec read_vehicle(const JsonReader& reader, const json& list, std::size_t index,
                         const std::optional<SpeedRange>& fleet_speed) {
  const std::string key = JsonReader::element("vehicles", index);
  const json& object = list[index];
  reader.expect_object(object, key, {"name", "start", "goal", "waypoints"}, {"speed"});
  VehicleSpec v;
  v.name = reader.text(object, key, "name");
  const bool safe =
      !v.name.empty() && v.name.front() != '.' &&
      std::all_of(v.name.begin(), v.name.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.';
      });
  if (!safe)
    reader.fail(JsonReader::child(key, "name"),
                "must be letters, digits, '-', '_' or '.', not starting with '.' (it names the "
                "vehicle's mission files; got \"" +
                    v.name + "\")");
  v.start = uav::read_point(reader, object, key, "start");
  v.goal = uav::read_point(reader, object, key, "goal");
  v.waypoints = uav::read_waypoints(reader, object, key);
  uav::check_endpoints_apart(reader, v.start, v.goal, JsonReader::child(key, "goal"));
  if (object.contains("speed")) {
    v.speed = read_speed(reader, object, key);
  } else if (fleet_speed) {
    v.speed = *fleet_speed;
  } else {
    reader.fail(JsonReader::child(key, "speed"),
                "missing, and the scenario has no speed for every vehicle");
  }
  return v;
}

double distance(const uav::Point3& a, const uav::Point3& b) {
  return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) +
                   (a.z - b.z) * (a.z - b.z));
}

std::vector<VehicleSpec> read_vehicles(const JsonReader& reader, const json& root) {
  const json& list = reader.array(root, "", "vehicles");
  if (list.empty()) reader.fail("vehicles", "must hold at least one vehicle");
  std::optional<SpeedRange> fleet_speed;
  if (root.contains("speed")) fleet_speed = read_speed(reader, root, "");
  std::vector<VehicleSpec> vehicles;
  std::set<std::string> names;
  for (std::size_t i = 0; i < list.size(); ++i) {
    vehicles.push_back(read_vehicle(reader, list, i, fleet_speed));
    if (!names.insert(vehicles.back().name).second)
      reader.fail(JsonReader::child(JsonReader::element("vehicles", i), "name"),
                  "'" + vehicles.back().name + "' names another vehicle already");
  }
  return vehicles;
}

void read_arrival(const JsonReader& reader, const json& root, FleetScenario& s) {
  const json& arrival = root.at("arrival");
  if (!arrival.is_object() || !arrival.contains("mode"))
    reader.expect_object(arrival, "arrival", {"mode"}, {"tolerance"});
  const std::string mode = reader.text(arrival, "arrival", "mode");
  if (mode == "free") {
    reader.expect_object(arrival, "arrival", {"mode"});
    s.arrival = ArrivalMode::free;
  } else if (mode == "simultaneous") {
    reader.expect_object(arrival, "arrival", {"mode", "tolerance"});
    s.arrival = ArrivalMode::simultaneous;
    s.tolerance = reader.number(arrival, "arrival", "tolerance");
    reader.require_non_negative(s.tolerance, "arrival.tolerance");
    reader.require_magnitude(s.tolerance, "arrival.tolerance", uav::kMaxScenarioLength);
  } else {
    reader.fail("arrival.mode", "must be \"simultaneous\" or \"free\" (got \"" + mode + "\")");
  }
}

// At t = 0 every vehicle is at its start, so starts closer than d could never be separated.
void check_starts_apart(const JsonReader& reader, const FleetScenario& s) {
  for (std::size_t i = 0; i < s.vehicles.size(); ++i)
    for (std::size_t j = i + 1; j < s.vehicles.size(); ++j) {
      const double gap = distance(s.vehicles[i].start, s.vehicles[j].start);
      if (gap < s.separation)
        reader.fail(JsonReader::child(JsonReader::element("vehicles", j), "start"),
                    "lies " + uav::format_number(gap) + " km from the start of '" +
                        s.vehicles[i].name + "', closer than the separation " +
                        uav::format_number(s.separation) + " km at t = 0");
    }
}

}  // namespace

FleetScenario parse_fleet_scenario(std::string_view text, const std::string& source,
                                   const std::filesystem::path& base_dir) {
  const JsonReader reader("scenario", source);
  const json root = reader.parse(text);
  reader.expect_object(
      root, "",
      {"name", "terrain", "threats", "weights", "bounds", "clearance", "vehicles", "separation",
       "arrival"},
      {"description", "penalty", "best_known_cost", "geo", "speed", "whole_segments"});
  FleetScenario s;
  s.world.source = source;
  uav::read_world(reader, root, base_dir, s.world);
  s.vehicles = read_vehicles(reader, root);
  s.separation = reader.number(root, "", "separation");
  reader.require_non_negative(s.separation, "separation");
  reader.require_magnitude(s.separation, "separation", uav::kMaxScenarioLength);
  read_arrival(reader, root, s);
  check_starts_apart(reader, s);
  s.world.start = s.vehicles.front().start;
  s.world.goal = s.vehicles.front().goal;
  s.world.waypoints = s.vehicles.front().waypoints;
  return s;
}

FleetScenario load_fleet_scenario_file(const std::filesystem::path& file) {
  return parse_fleet_scenario(uav::read_text_file(file, "scenario"), file.string(),
                              file.parent_path());
}

}  // namespace columba::fleet
