#include "columba/mission/import.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "columba/campaign/report_keys.hpp"
#include "columba/error.hpp"
#include "columba/path.hpp"
#include "format_io.hpp"

namespace columba::mission {

namespace keys = campaign::report_keys;

namespace {

Eigen::Vector3d vec(const nlohmann::json& p) {
  return {p[0].get<double>(), p[1].get<double>(), p[2].get<double>()};
}

// The ground under arbitrary points, from the problem's own report: the points become the
// waypoints of a decision vector (W at a time, the last repeated to fill), and each point takes
// the "ground" of the reported vertex nearest to it horizontally — the same point up to the
// rounding of the path form's change of frame, so the same terrain height.
std::vector<double> problem_ground(const Problem& problem, const PathForm& form,
                                   const std::vector<Eigen::Vector3d>& points) {
  const auto w = static_cast<std::size_t>(form.waypoint_count());
  std::vector<double> ground;
  for (std::size_t first = 0; first < points.size(); first += w) {
    std::vector<Vector> batch;
    for (std::size_t i = 0; i < w; ++i)
      batch.push_back(points[std::min(first + i, points.size() - 1)]);
    const nlohmann::json report = problem.report(form.waypoints_to_decision(batch));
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

void check_endpoint(const Eigen::Vector3d& mission, const Vector& problem, const char* which,
                    double tolerance_m, const std::string& file) {
  const double metres = 1000.0 * (mission - Eigen::Vector3d(problem)).norm();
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
    return problem_ground(problem, *form, points);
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

}  // namespace columba::mission
