// QGroundControl's Plan file (docs.qgroundcontrol.com, "Plan File Format"): fileType "Plan",
// version 1; mission version 2 of SimpleItems; geoFence version 2 with the threats as exclusion
// circles (version 1 each); rallyPoints version 2 ([latitude, longitude, altitude above home]).

#include <nlohmann/json.hpp>

#include "columba/error.hpp"
#include "format_io.hpp"
#include "mission_reader.hpp"

namespace columba::mission {

namespace {

using nlohmann::json;

AltitudeReference reference(const ExportOptions& options) {
  return options.altitude.value_or(AltitudeReference::kAmsl);
}

// params: param1..4 as the command wants them, then latitude, longitude, altitude. A null
// param4 is QGC's NaN: the yaw is left to the vehicle.
json item(int sequence, int command, const json& first_three, const Mission& m, const Vertex& v,
          AltitudeReference ref) {
  json params = first_three;
  params.push_back(nullptr);
  params.push_back(v.position.latitude_deg);
  params.push_back(v.position.longitude_deg);
  params.push_back(m.height(v, ref));
  return {{"type", "SimpleItem"}, {"command", command},   {"frame", static_cast<int>(ref)},
          {"params", params},     {"autoContinue", true}, {"doJumpId", sequence}};
}

// The vehicle's ground speed from the first waypoint on, in MAV_FRAME_MISSION (2), as QGC
// writes a speed change.
json speed_item(int sequence, double speed_mps) {
  return {{"type", "SimpleItem"}, {"command", kDoChangeSpeed},
          {"frame", 2},           {"params", {kGroundSpeed, speed_mps, -1, 0, 0, 0, 0}},
          {"autoContinue", true}, {"doJumpId", sequence}};
}

json mission_object(const Mission& m, const ExportOptions& options) {
  const AltitudeReference ref = reference(options);
  json items = json::array();
  items.push_back(item(1, kNavTakeoff, {0, 0, 0}, m, m.path.front(), ref));
  if (m.speed_mps) items.push_back(speed_item(2, *m.speed_mps));
  for (std::size_t j = 1; j < m.path.size(); ++j)
    items.push_back(item(static_cast<int>(items.size()) + 1, kNavWaypoint,
                         {0, options.acceptance_radius_m, 0}, m, m.path[j], ref));
  return {{"version", 2},
          {"firmwareType", firmware_type(options.firmware)},
          {"vehicleType", vehicle_type(options.vehicle)},
          {"cruiseSpeed", options.cruise_speed},
          {"hoverSpeed", options.hover_speed},
          {"plannedHomePosition", {m.home.latitude_deg, m.home.longitude_deg, m.home.amsl_m}},
          {"items", std::move(items)}};
}

json geofence(const Mission& m) {
  json circles = json::array();
  for (const NoFlyZone& z : m.threats)
    circles.push_back(
        {{"circle", {{"center", {z.latitude_deg, z.longitude_deg}}, {"radius", z.radius_m}}},
         {"inclusion", false},
         {"version", 1}});
  return {{"version", 2}, {"circles", std::move(circles)}, {"polygons", json::array()}};
}

// The goal's ground, so a vehicle told to return lands where the mission ends, not back home.
json rally_points(const Mission& m) {
  const Vertex& goal = m.path.back();
  return {{"version", 2},
          {"points",
           {{goal.position.latitude_deg, goal.position.longitude_deg,
             goal.ground_amsl_m - m.home.amsl_m}}}};
}

// A member that must be there; the message says what it is for.
const json& member(const JsonReader& reader, const json& object, const std::string& parent,
                   const char* name, const char* what) {
  const std::string key = JsonReader::child(parent, name);
  if (!object.is_object())
    reader.fail(parent.empty() ? "(root)" : parent,
                std::string("must be an object (got ") + object.type_name() + ")");
  if (!object.contains(name)) reader.fail(key, std::string("missing (") + what + ")");
  return object[name];
}

// plannedHomePosition: [latitude, longitude, altitude AMSL].
ImportedVertex home_of(const MissionReader& reader, const json& mission) {
  const std::string key = "mission.plannedHomePosition";
  const json& home = reader.json().array(
      member(reader.json(), mission, "mission", "plannedHomePosition", "the home position"), key);
  if (home.size() != 3)
    reader.json().fail(key, "must be [latitude, longitude, altitude AMSL] (got " +
                                std::to_string(home.size()) + " values)");
  double v[3];
  for (std::size_t i = 0; i < 3; ++i)
    v[i] = reader.json().number(home[i], JsonReader::element(key, i));
  return reader.vertex(key, v[0], v[1], v[2], AltitudeReference::kAmsl);
}

// params[4] and params[5]: a number; or null for a take-off, which QGC writes without a position
// for multirotors: it starts above home.
double coordinate(const JsonReader& reader, const json& params, std::size_t index,
                  const std::string& key, bool take_off, double home) {
  if (take_off && params[index].is_null()) return home;
  return reader.number(params[index], JsonReader::element(key, index));
}

// A MAV_CMD_DO_CHANGE_SPEED: the path's speed, the last one set before the goal.
void read_speed(const MissionReader& reader, const json& item, const std::string& where,
                ImportedPath& path) {
  const std::string key = JsonReader::child(where, "params");
  const json& p = reader.json().array(
      member(reader.json(), item, where, "params", "the seven parameters"), key);
  if (p.size() < 2)
    reader.json().fail(key, "a speed change needs param1 (the type) and param2 (the speed)");
  const double type = reader.json().number(p[0], JsonReader::element(key, 0));
  const double speed = reader.json().number(p[1], JsonReader::element(key, 1));
  if (const auto set = path_speed(reader, where, type, speed)) path.speed_mps = set;
}

void read_item(const MissionReader& reader, const json& item, std::size_t index,
               const ImportedVertex& home, ImportedPath& path) {
  const JsonReader& json_reader = reader.json();
  const std::string where = "mission.items[" + std::to_string(index) + "]";
  const std::string type = json_reader.text(member(json_reader, item, where, "type", "SimpleItem"),
                                            JsonReader::child(where, "type"));
  if (type != "SimpleItem")
    json_reader.fail(JsonReader::child(where, "type"),
                     "only SimpleItems can be read (got \"" + type +
                         "\"; a ComplexItem such as a survey is not a path)");
  const long long command =
      json_reader.integer(member(json_reader, item, where, "command", "the MAV_CMD"),
                          JsonReader::child(where, "command"));
  if (command == kDoChangeSpeed) return read_speed(reader, item, where, path);
  if (command != kNavWaypoint && command != kNavTakeoff) return;  // loiters and the like
  const long long frame =
      json_reader.integer(member(json_reader, item, where, "frame", "the MAV_FRAME"),
                          JsonReader::child(where, "frame"));
  const std::string key = JsonReader::child(where, "params");
  const json& p =
      json_reader.array(member(json_reader, item, where, "params", "the seven parameters"), key);
  if (p.size() != 7)
    json_reader.fail(key, "must be seven values (param1..4, latitude, longitude, altitude; got " +
                              std::to_string(p.size()) + ")");
  const bool take_off = command == kNavTakeoff;
  const double latitude = coordinate(json_reader, p, 4, key, take_off, home.latitude_deg);
  const double longitude = coordinate(json_reader, p, 5, key, take_off, home.longitude_deg);
  const double height = json_reader.number(p[6], JsonReader::element(key, 6));
  const AltitudeReference ref =
      reference_of_frame(frame, "mission '" + reader.file() + "': key '" + where + ".frame'");
  path.vertices.push_back(reader.vertex(where, latitude, longitude, height, ref));
}

}  // namespace

std::string write_plan(const Mission& m, const ExportOptions& options) {
  const json plan = {{"fileType", "Plan"},         {"version", 1},
                     {"groundStation", "Columba"}, {"mission", mission_object(m, options)},
                     {"geoFence", geofence(m)},    {"rallyPoints", rally_points(m)}};
  return plan.dump(4) + "\n";
}

ImportedPath read_plan(const std::string& file, const std::string& text) {
  const MissionReader reader(file);
  const JsonReader& json_reader = reader.json();
  const nlohmann::json plan = json_reader.parse(text);
  const std::string file_type = json_reader.text(
      member(json_reader, plan, "", "fileType", "a QGroundControl plan has \"fileType\": \"Plan\""),
      "fileType");
  if (file_type != "Plan")
    json_reader.fail("fileType",
                     "must be \"Plan\", a QGroundControl plan (got \"" + file_type + "\")");
  const nlohmann::json& mission = member(json_reader, plan, "", "mission", "the mission's items");
  const nlohmann::json& items = json_reader.array(
      member(json_reader, mission, "mission", "items", "the mission's items"), "mission.items");
  const ImportedVertex home = home_of(reader, mission);
  ImportedPath path;
  path.home_amsl_m = home.height_m;
  for (std::size_t i = 0; i < items.size(); ++i) read_item(reader, items[i], i, home, path);
  return path;
}

}  // namespace columba::mission
