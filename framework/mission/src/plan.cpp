// QGroundControl's Plan file (docs.qgroundcontrol.com, "Plan File Format"): fileType "Plan",
// version 1; mission version 2 of SimpleItems; geoFence version 2 with the threats as exclusion
// circles (version 1 each); rallyPoints version 2 ([latitude, longitude, altitude above home]).

#include <nlohmann/json.hpp>

#include "columba/error.hpp"
#include "format_io.hpp"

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

json mission_object(const Mission& m, const ExportOptions& options) {
  const AltitudeReference ref = reference(options);
  json items = json::array();
  items.push_back(item(1, kNavTakeoff, {0, 0, 0}, m, m.path.front(), ref));
  for (std::size_t j = 1; j < m.path.size(); ++j)
    items.push_back(item(static_cast<int>(j) + 1, kNavWaypoint, {0, options.acceptance_radius_m, 0},
                         m, m.path[j], ref));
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

[[noreturn]] void fail(const std::string& file, const std::string& what) {
  throw usage_error("mission '" + file + "': " + what);
}

double number_or(const json& value, double otherwise) {
  return value.is_number() ? value.get<double>() : otherwise;
}

void read_item(const std::string& file, const json& item, std::size_t index, const json& home,
               ImportedPath& path) {
  const std::string where = "mission.items[" + std::to_string(index) + "]";
  if (!item.is_object() || item.value("type", "") != "SimpleItem")
    fail(file,
         where + ": only SimpleItems can be read (a ComplexItem such as a survey is not a path)");
  const int command = item.value("command", -1);
  if (command != kNavWaypoint && command != kNavTakeoff) return;  // speed changes and the like
  const json& p = item.value("params", json());
  if (!p.is_array() || p.size() != 7 || !p[6].is_number())
    fail(file, where + ": params must be seven values, the last the altitude");
  ImportedVertex v;
  // A take-off without a position (QGC writes none for multirotors) starts above home.
  v.latitude_deg = number_or(p[4], home[0].get<double>());
  v.longitude_deg = number_or(p[5], home[1].get<double>());
  v.height_m = p[6].get<double>();
  v.reference = reference_of_frame(item.value("frame", -1), "mission '" + file + "': " + where);
  path.vertices.push_back(v);
}

}  // namespace

std::string write_plan(const Mission& m, const ExportOptions& options) {
  const json plan = {{"fileType", "Plan"},         {"version", 1},
                     {"groundStation", "Columba"}, {"mission", mission_object(m, options)},
                     {"geoFence", geofence(m)},    {"rallyPoints", rally_points(m)}};
  return plan.dump(4) + "\n";
}

ImportedPath read_plan(const std::string& file, const std::string& text) {
  json plan;
  try {
    plan = json::parse(text);
  } catch (const json::parse_error& e) {
    fail(file, std::string("not JSON: ") + e.what());
  }
  if (!plan.is_object() || plan.value("fileType", "") != "Plan")
    fail(file, "not a QGroundControl plan (no \"fileType\": \"Plan\")");
  const json& mission = plan.value("mission", json());
  if (!mission.is_object() || !mission.contains("items") || !mission["items"].is_array())
    fail(file, "no mission.items");
  const json& home = mission.value("plannedHomePosition", json());
  if (!home.is_array() || home.size() != 3 || !home[0].is_number() || !home[1].is_number() ||
      !home[2].is_number())
    fail(file, "mission.plannedHomePosition must be [latitude, longitude, altitude AMSL]");
  ImportedPath path;
  path.home_amsl_m = home[2].get<double>();
  for (std::size_t i = 0; i < mission["items"].size(); ++i)
    read_item(file, mission["items"][i], i, home, path);
  return path;
}

}  // namespace columba::mission
