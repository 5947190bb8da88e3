#include "columba/mission/import.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "columba/campaign/report_keys.hpp"
#include "columba/error.hpp"
#include "columba/mission/fleet.hpp"
#include "columba/path.hpp"
#include "format_io.hpp"

namespace columba::mission {

namespace keys = campaign::report_keys;

namespace {

Eigen::Vector3d vec(const nlohmann::json& p) {
  return {p[0].get<double>(), p[1].get<double>(), p[2].get<double>()};
}

// The report of a path whose W waypoints are the given points: the problem's report, or one
// vehicle's of a fleet's.
using PathReport = std::function<nlohmann::json(const std::vector<Vector>&)>;

// The ground under arbitrary points, from the problem's own reports: the points become the
// waypoints of a path (W at a time, the last repeated to fill), and each point takes the "ground"
// of the reported vertex nearest to it horizontally — the same point up to the rounding of the
// path form's change of frame, so the same terrain height.
std::vector<double> reported_ground(const PathReport& report_of, int waypoint_count,
                                    const std::vector<Eigen::Vector3d>& points) {
  const auto w = static_cast<std::size_t>(waypoint_count);
  std::vector<double> ground;
  for (std::size_t first = 0; first < points.size(); first += w) {
    std::vector<Vector> batch;
    for (std::size_t i = 0; i < w; ++i)
      batch.push_back(points[std::min(first + i, points.size() - 1)]);
    const nlohmann::json report = report_of(batch);
    std::vector<Eigen::Vector3d> vertices{vec(report.at(keys::start))};
    for (const auto& p : report.at(keys::waypoints)) vertices.push_back(vec(p));
    vertices.push_back(vec(report.at(keys::goal)));
    const auto& heights = report.at(keys::ground);
    for (std::size_t i = first; i < std::min(first + w, points.size()); ++i) {
      std::size_t nearest = 0;
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t j = 0; j < vertices.size(); ++j) {
        const double d = (vertices[j] - points[i]).head<2>().squaredNorm();
        if (d < best) best = d, nearest = j;
      }
      ground.push_back(heights.at(nearest).get<double>());
    }
  }
  return ground;
}

double metres_between(const Eigen::Vector3d& mission, const Eigen::Vector3d& problem) {
  return 1000.0 * (mission - problem).norm();
}

void check_endpoint(const Eigen::Vector3d& mission, const Vector& problem, const char* which,
                    double tolerance_m, const std::string& file) {
  const double metres = metres_between(mission, Eigen::Vector3d(problem));
  if (!(metres <= tolerance_m))
    throw usage_error("mission '" + file + "': its " + which + " lies " + exact(metres) +
                      " m from the problem's " + which + " (tolerance " + exact(tolerance_m) +
                      " m, --endpoint-tolerance); the problem fixes start and goal");
}

// A vertex of the file that PROJ cannot bring into the problem's frame (too far round the Earth
// from its origin) is the file's fault: a usage error naming it.
Eigen::Vector3d to_local(const LocalFrame& frame, const Geodetic& point, const std::string& file,
                         const std::string& item) {
  try {
    return frame.to_local(point);
  } catch (const Error& e) {
    throw usage_error("mission '" + file + "': " + (item.empty() ? "a vertex" : item) + ": " +
                      e.what());
  }
}

}  // namespace

std::vector<Eigen::Vector3d> local_vertices(const ImportedPath& path, const LocalFrame& frame,
                                            const GroundFunction& ground, const std::string& file) {
  std::vector<Eigen::Vector3d> local;
  std::vector<std::size_t> above_terrain;
  for (const ImportedVertex& v : path.vertices) {
    double amsl = v.height_m;
    if (v.reference == AltitudeReference::kHome) {
      if (!path.home_amsl_m)
        throw usage_error("mission '" + file +
                          "': altitudes relative to home, but no home altitude");
      amsl += *path.home_amsl_m;
    }
    local.push_back(to_local(frame, {v.latitude_deg, v.longitude_deg, amsl}, file, v.item));
    if (v.reference == AltitudeReference::kTerrain) above_terrain.push_back(local.size() - 1);
  }
  if (above_terrain.empty()) return local;
  std::vector<Eigen::Vector3d> points;
  for (const std::size_t i : above_terrain) points.push_back(local[i]);
  const std::vector<double> heights = ground(points);
  // to_local read the height above terrain as AMSL: z = (h − A)/1000; the point is h above z_g.
  for (std::size_t k = 0; k < above_terrain.size(); ++k) {
    const ImportedVertex& v = path.vertices[above_terrain[k]];
    local[above_terrain[k]].z() = heights[k] + v.height_m / 1000.0;
  }
  return local;
}

std::vector<Eigen::Vector3d> resample_interior(const std::vector<Eigen::Vector3d>& polyline,
                                               int count) {
  std::vector<double> along{0};
  for (std::size_t i = 1; i < polyline.size(); ++i)
    along.push_back(along.back() + (polyline[i] - polyline[i - 1]).norm());
  std::vector<Eigen::Vector3d> points;
  std::size_t segment = 1;
  for (int k = 1; k <= count; ++k) {
    const double s = along.back() * k / (count + 1);
    while (segment + 1 < polyline.size() && along[segment] < s) ++segment;
    const double length = along[segment] - along[segment - 1];
    const double t = length > 0 ? (s - along[segment - 1]) / length : 0;
    points.push_back(polyline[segment - 1] + t * (polyline[segment] - polyline[segment - 1]));
  }
  return points;
}

Vector import_mission(const Problem& problem, const std::filesystem::path& file, Format format,
                      const ImportSettings& settings) {
  settings.validate();
  const PathForm* form = problem.path_form();
  if (form == nullptr)
    throw usage_error("problem '" + problem.name() +
                      "' has no path form, so it takes no --mission");
  const Vector centre = (problem.bounds().lower + problem.bounds().upper) / 2;
  const LocalFrame frame =
      frame_from_report(problem.report(centre), "problem '" + problem.name() + "'");
  const ImportedPath path = read_mission(file, format);
  const auto ground = [&](const std::vector<Eigen::Vector3d>& points) {
    return reported_ground(
        [&](const std::vector<Vector>& batch) {
          return problem.report(form->waypoints_to_decision(batch));
        },
        form->waypoint_count(), points);
  };
  const std::vector<Eigen::Vector3d> local = local_vertices(path, frame, ground, file.string());
  check_endpoint(local.front(), form->start(), "start", settings.endpoint_tolerance_m,
                 file.string());
  check_endpoint(local.back(), form->goal(), "goal", settings.endpoint_tolerance_m, file.string());
  const int w = form->waypoint_count();
  std::vector<Eigen::Vector3d> interior(local.begin() + 1, local.end() - 1);
  if (static_cast<int>(interior.size()) != w) {
    if (!settings.resample)
      throw usage_error("mission '" + file.string() + "' has " + std::to_string(interior.size()) +
                        " waypoints between start and goal, problem '" + problem.name() + "' " +
                        std::to_string(w) + "; give --resample to lay " + std::to_string(w) +
                        " along its path, or set the problem's waypoint count (uav_path: "
                        "--problem-opt waypoints=" +
                        std::to_string(interior.size()) + ")");
    interior = resample_interior(local, w);
  }
  return form->waypoints_to_decision(std::vector<Vector>(interior.begin(), interior.end()));
}

namespace {

// One vehicle's path as read: the file it came from (for messages) and what it holds.
struct VehiclePath {
  std::string file;  // "dir/fleet-alpha.plan", or "dir/fleet.kml, path 1 ('alpha')"
  ImportedPath path;
};

std::string names_of(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

// Every vehicle's path, in the order of `names`: each its own file FILE-NAME.EXT (.plan,
// .waypoints), or the paths of the one file, matched to the vehicles by name.
std::vector<VehiclePath> fleet_paths(const std::filesystem::path& file, Format format,
                                     const std::vector<std::string>& names,
                                     const std::string& problem) {
  std::vector<VehiclePath> paths(names.size());
  if (!holds_fleet(format)) {
    for (std::size_t k = 0; k < names.size(); ++k) {
      const std::filesystem::path own = vehicle_file(file, names[k], "problem '" + problem + "'");
      if (!std::filesystem::is_regular_file(own))
        throw usage_error("mission '" + own.string() + "' of vehicle '" + names[k] +
                          "': no such file; a fleet's " + to_string(format) +
                          " mission is one file per vehicle, FILE-NAME" + extension(format) +
                          " for --mission FILE" + extension(format) +
                          ", as run --mission-out and export write it (vehicles of problem '" +
                          problem + "': " + names_of(names) + ")");
      paths[k] = {own.string(), read_mission(own, format)};
    }
    return paths;
  }
  std::vector<ImportedPath> read = read_missions(file, format);
  const std::string where = "mission '" + file.string() + "'";
  if (read.size() != names.size())
    throw usage_error(where + " holds " + std::to_string(read.size()) +
                      (read.size() == 1 ? " path" : " paths") + ", problem '" + problem + "' has " +
                      std::to_string(names.size()) + " vehicles (" + names_of(names) +
                      "); a fleet's " + to_string(format) +
                      " file holds every vehicle's path, each named by its vehicle");
  for (ImportedPath& path : read) {
    const auto at = std::find(names.begin(), names.end(), path.name);
    if (at == names.end())
      throw usage_error(where + ": " + path.item + " names no vehicle of problem '" + problem +
                        "' (" + names_of(names) + ")");
    VehiclePath& slot = paths[static_cast<std::size_t>(at - names.begin())];
    if (!slot.file.empty())
      throw usage_error(where + ": " + path.item + ": vehicle '" + path.name +
                        "' has a path already (" + slot.path.item + ")");
    slot = {file.string() + ", " + path.item, std::move(path)};
  }
  return paths;
}

// Vehicle k's endpoints against the fleet's: a path that starts and ends at another vehicle's
// start and goal is that vehicle's, and said so.
void check_vehicle_endpoints(const std::vector<Eigen::Vector3d>& local,
                             const nlohmann::json& vehicles, std::size_t k, double tolerance_m,
                             const std::string& file) {
  const auto off = [&](std::size_t j) {
    return std::max(metres_between(local.front(), vec(vehicles[j].at(keys::start))),
                    metres_between(local.back(), vec(vehicles[j].at(keys::goal))));
  };
  const std::string name = vehicles[k].at("name").get<std::string>();
  if (off(k) <= tolerance_m) return;
  for (std::size_t j = 0; j < vehicles.size(); ++j)
    if (j != k && off(j) <= tolerance_m)
      throw usage_error("mission '" + file + "' holds the path of vehicle '" +
                        vehicles[j].at("name").get<std::string>() +
                        "' (its start and goal), not of vehicle '" + name + "'");
  for (const char* which : {keys::start, keys::goal}) {
    const auto& point = which == keys::start ? local.front() : local.back();
    const double metres = metres_between(point, vec(vehicles[k].at(which)));
    if (!(metres <= tolerance_m))
      throw usage_error("mission '" + file + "' (vehicle '" + name + "'): its " + which + " lies " +
                        exact(metres) + " m from the vehicle's " + which + " (tolerance " +
                        exact(tolerance_m) +
                        " m, --endpoint-tolerance); the problem fixes every vehicle's start and "
                        "goal");
  }
}

// The file's interior vertices as vehicle `name`'s W waypoints, resampled when asked.
std::vector<Eigen::Vector3d> vehicle_waypoints(const std::vector<Eigen::Vector3d>& local, int w,
                                               const ImportSettings& settings,
                                               const std::string& file, const std::string& name) {
  std::vector<Eigen::Vector3d> interior(local.begin() + 1, local.end() - 1);
  if (static_cast<int>(interior.size()) == w) return interior;
  if (!settings.resample)
    throw usage_error("mission '" + file + "' has " + std::to_string(interior.size()) +
                      " waypoints between start and goal, vehicle '" + name + "' " +
                      std::to_string(w) + "; give --resample to lay " + std::to_string(w) +
                      " along its path, or set every vehicle's waypoint count (uav_fleet: "
                      "--problem-opt waypoints=" +
                      std::to_string(interior.size()) + ")");
  return resample_interior(local, w);
}

nlohmann::json points_json(const std::vector<Vector>& points) {
  nlohmann::json array = nlohmann::json::array();
  for (const Vector& p : points) array.push_back({p[0], p[1], p[2]});
  return array;
}

}  // namespace

Vector import_fleet_mission(const Problem& problem, const std::filesystem::path& file,
                            Format format, const ImportSettings& settings) {
  settings.validate();
  const std::string who = "problem '" + problem.name() + "'";
  const Vector centre = (problem.bounds().lower + problem.bounds().upper) / 2;
  const nlohmann::json report = problem.report(centre);
  if (!is_fleet_report(report) || !problem.can_import())
    throw usage_error(who +
                      " is no fleet whose paths can be imported (its report has no "
                      "\"vehicles\", or it imports no point)");
  const LocalFrame frame = frame_from_report(report, who);
  const nlohmann::json& vehicles = report["vehicles"];
  // The description import_point takes: every vehicle's name, waypoints and speed, first at the
  // middle of the bounds (the other vehicles while a vehicle's ground is looked up).
  nlohmann::json description = {{"vehicles", nlohmann::json::array()}};
  std::vector<std::string> names;
  for (const auto& v : vehicles) {
    names.push_back(v.at("name").get<std::string>());
    description["vehicles"].push_back(
        {{"name", v.at("name")}, {"waypoints", v.at(keys::waypoints)}, {"speed", v.at("speed")}});
  }
  const std::vector<VehiclePath> paths = fleet_paths(file, format, names, problem.name());
  nlohmann::json imported = description;
  for (std::size_t k = 0; k < paths.size(); ++k) {
    const VehiclePath& source = paths[k];
    if (!source.path.speed_mps)
      throw usage_error("mission '" + source.file + "' sets no speed for vehicle '" + names[k] +
                        "' (a MAV_CMD_DO_CHANGE_SPEED item, or the path's speed_mps, as columba "
                        "writes it); a fleet's separation and arrival depend on every vehicle's "
                        "speed");
    const int w = static_cast<int>(vehicles[k].at(keys::waypoints).size());
    const auto ground = [&](const std::vector<Eigen::Vector3d>& points) {
      return reported_ground(
          [&](const std::vector<Vector>& batch) {
            nlohmann::json probe = description;
            probe["vehicles"][k]["waypoints"] = points_json(batch);
            return problem.report(problem.import_point(probe))["vehicles"][k];
          },
          w, points);
    };
    const auto local = local_vertices(source.path, frame, ground, source.file);
    check_vehicle_endpoints(local, vehicles, k, settings.endpoint_tolerance_m, source.file);
    const auto waypoints = vehicle_waypoints(local, w, settings, source.file, names[k]);
    imported["vehicles"][k]["waypoints"] =
        points_json(std::vector<Vector>(waypoints.begin(), waypoints.end()));
    imported["vehicles"][k]["speed"] = *source.path.speed_mps / 1000.0;
  }
  return problem.import_point(imported);
}

}  // namespace columba::mission
